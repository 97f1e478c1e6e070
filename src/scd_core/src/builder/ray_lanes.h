/**
 * @file ray_lanes.h
 * @brief Walks several rays side by side, one step of each per round and without branches,
 *        through their safe steps (see beginRay) (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_RAY_LANES_H
#define SCD_CORE_BUILDER_RAY_LANES_H

#include <algorithm>
#include <cstddef>
#include <cstdint>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "ray_caster.h"
#include "simd.h"

namespace spatial_change_detection
{
namespace builder
{
namespace lanes_detail
{
/** A walk's remaining steps after its safe ones: stepWalk until it ends. */
template <class Visit>
inline void finishWalk(RayWalk w, const Visit& visit)
{
  while (stepWalk(w, visit))
  {
  }
}

/** The scalar walk of cast(): safe steps without tests, then stepWalk. */
template <class Visit>
inline void walkOne(RayWalk w, const Visit& visit)
{
  for (std::int64_t n = w.safe_steps; n > 0; --n)
  {
    stepOnly(w);
    visit(w.index);
  }
  finishWalk(w, visit);
}

#if defined(__x86_64__)
constexpr unsigned kLanes = 4;
// GCC/Clang vector extensions, compiled for AVX2 (walkRaysInLanes): on SSE2 GCC made scalar code.
typedef double Doubles __attribute__((vector_size(8 * kLanes)));
typedef std::int64_t Ints __attribute__((vector_size(8 * kLanes)));

/** The walks of kLanes rays, one per lane of each vector. */
struct Lanes
{
  Doubles t[3], d[3];
  Ints s[3], index;

  void load(unsigned l, const RayWalk& w)
  {
    for (unsigned a = 0; a < 3; ++a)
    {
      t[a][l] = w.t[a];
      d[a][l] = w.d[a];
      s[a][l] = w.s[a];
    }
    index[l] = w.index;
  }
  void unload(unsigned l, RayWalk* w) const
  {
    for (unsigned a = 0; a < 3; ++a)
      w->t[a] = t[a][l];
    w->index = index[l];
  }

  /**
   * stepOnly on every lane: the same comparisons, so the same axis (x only if strictly smallest,
   * then y, else z), and the same sums (t + d, or t + 0 on the other axes, which leaves t as it
   * is). Masks instead of branches: which axis comes next follows no pattern a predictor learns,
   * and a mispredicted step cost as much as several steps.
   */
  void step()
  {
    const Ints lt_xy = t[0] < t[1], lt_xz = t[0] < t[2], lt_yz = t[1] < t[2];
    const Ints mx = lt_xy & lt_xz;
    const Ints my = ~lt_xy & lt_yz;
    const Ints mz = ~(mx | my);
    index += (s[0] & mx) | (s[1] & my) | (s[2] & mz);
    t[0] += (Doubles)((Ints)d[0] & mx);
    t[1] += (Doubles)((Ints)d[1] & my);
    t[2] += (Doubles)((Ints)d[2] & mz);
  }
};

/**
 * For each ray r in [first, last): begin(r, &walk) starts it (marking its first voxel) and
 * returns whether it has more voxels; then marker.markFree(i) marks every voxel of the walk, as
 * walkOne(walk) would. kLanes rays walk their safe steps side by side, in rounds as long as the
 * shortest lane's remaining safe steps; a lane that ends takes the next ray. The visits come in
 * another order than ray by ray, the same set. Needs AVX2 (the caller checks).
 */
template <class Begin, class Marker>
__attribute__((target("avx2"))) inline void walkRaysInLanes(std::size_t first, std::size_t last, const Begin& begin,
                                                            const Marker& marker)
{
  const auto visit = [&marker](std::int64_t i) { marker.markFree(i); };
  // A copy whose address never escapes stays in registers: byte stores may alias anything else.
  const Marker hot = marker;
  Lanes lanes;
  RayWalk walks[kLanes];  // each lane's walk, for its d, s, end tests (t and index live in lanes)
  std::int64_t remaining[kLanes];
  std::size_t next = first;
  // Starts the next ray with safe steps in lane l (rays without are walked at once).
  const auto fill = [&](unsigned l) {
    while (next < last)
    {
      RayWalk w;
      if (!begin(next++, &w))
        continue;
      if (w.safe_steps <= 0)
      {
        finishWalk(w, visit);
        continue;
      }
      walks[l] = w;
      remaining[l] = w.safe_steps;
      lanes.load(l, w);
      return true;
    }
    return false;
  };
  unsigned filled = 0;
  while (filled < kLanes && fill(filled))
    ++filled;
  if (filled < kLanes)
  {
    for (unsigned l = 0; l < filled; ++l)
      walkOne(walks[l], visit);
    return;
  }
  while (true)
  {
    const std::int64_t m = *std::min_element(remaining, remaining + kLanes);
    // The walks in locals whose address is never taken, so that the byte stores (which may alias
    // anything in memory) do not make the compiler store and reload them at every step.
    Lanes run = lanes;
    for (std::int64_t n = m; n > 0; --n)
    {
      run.step();
      const __m256i at = reinterpret_cast<__m256i>(run.index);
      const __m128i low = _mm256_castsi256_si128(at), high = _mm256_extracti128_si256(at, 1);
      hot.markFree(_mm_cvtsi128_si64(low));
      hot.markFree(_mm_extract_epi64(low, 1));
      hot.markFree(_mm_cvtsi128_si64(high));
      hot.markFree(_mm_extract_epi64(high, 1));
    }
    lanes = run;
    for (unsigned l = 0; l < kLanes; ++l)
    {
      remaining[l] -= m;
      if (remaining[l] != 0)
        continue;
      lanes.unload(l, &walks[l]);
      finishWalk(walks[l], visit);
      if (fill(l))
        continue;
      // No ray left for this lane: the others end on their own.
      for (unsigned o = 0; o < kLanes; ++o)
      {
        if (o == l)
          continue;
        lanes.unload(o, &walks[o]);
        walks[o].safe_steps = o < l ? remaining[o] : remaining[o] - m;  // lanes after l: not yet counted down
        walkOne(walks[o], visit);
      }
      return;
    }
  }
}
#endif  // __x86_64__
}  // namespace lanes_detail

/**
 * For each ray r in [first, last): begin(r, &walk) starts it (marking its first voxel) and
 * returns whether it has more voxels; then marker.markFree(i) marks each further voxel of the
 * walk. In lanes where the CPU has AVX2, else ray by ray.
 */
template <class Begin, class Marker>
inline void walkRays(std::size_t first, std::size_t last, const Begin& begin, const Marker& marker)
{
#if defined(__x86_64__)
  if (useAvx2())
  {
    lanes_detail::walkRaysInLanes(first, last, begin, marker);
    return;
  }
#endif
  const auto visit = [&marker](std::int64_t i) { marker.markFree(i); };
  for (std::size_t r = first; r < last; ++r)
  {
    RayWalk w;
    if (begin(r, &w))
      lanes_detail::walkOne(w, visit);
  }
}

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_RAY_LANES_H
