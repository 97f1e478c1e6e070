/**
 * @file point_keys.h
 * @brief A run of points to endpoint keys, near ones sorted into slab classes (the loop of
 *        Scan::keysOf), scalar or with AVX2 (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_POINT_KEYS_H
#define SCD_CORE_BUILDER_POINT_KEYS_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <octomap/OcTreeKey.h>
#include <octomap/octomap_types.h>

#include "point_key.h"
#include "simd.h"
#include "voxel_marks.h"

namespace spatial_change_detection
{
namespace builder
{
/** Which of `classes` (a power of two) the key's z-slab of 8 voxels falls in. */
inline unsigned slabClass(const octomap::OcTreeKey& k, unsigned classes)
{
  return (unsigned(k[2]) >> 3) & (classes - 1);
}

/** What a run of points gave (see pointKeys). */
struct PointKeysOut
{
  octomap::OcTreeKey lo, hi;  // grown over the near keys; start: the caller's
  std::size_t skipped = 0;    // points without a key
};

namespace keys_detail
{
/**
 * The near key k: written to every class's slot, and only its class's slot moves on, only for a
 * key other than the one before (no branch: whether a pixel starts a new voxel follows no
 * pattern a predictor learns).
 */
template <unsigned kClasses>
inline void putNear(const octomap::OcTreeKey& k, std::uint64_t packed, std::uint64_t* previous,
                    octomap::OcTreeKey* out[kClasses])
{
  const unsigned in_class = slabClass(k, kClasses);
  for (unsigned c = 0; c < kClasses; ++c)
  {
    *out[c] = k;
    out[c] += (packed != *previous) & (in_class == c);
  }
  *previous = packed;
}

inline void grow(octomap::OcTreeKey* lo, octomap::OcTreeKey* hi, const octomap::OcTreeKey& k)
{
  for (unsigned i = 0; i < 3; ++i)
  {
    (*lo)[i] = std::min((*lo)[i], k[i]);
    (*hi)[i] = std::max((*hi)[i], k[i]);
  }
}

/** pointKeys, one point at a time. */
template <unsigned kClasses, class Far>
void pointKeysScalar(const octomap::point3d* points, std::size_t n, double factor, const octomap::OcTreeKey& origin,
                     long reach, octomap::OcTreeKey* out[kClasses], PointKeysOut* result, const Far& far)
{
  std::uint64_t previous = ~std::uint64_t(0);  // no key packs to this
  for (std::size_t j = 0; j < n; ++j)
  {
    octomap::OcTreeKey k;
    if (!pointKey(factor, points[j], &k))
    {
      ++result->skipped;
      continue;
    }
    bool near = true;
    for (unsigned i = 0; i < 3; ++i)
      near = near && std::labs(long(k[i]) - long(origin[i])) <= reach;
    if (near)
    {
      putNear<kClasses>(k, packKey(k), &previous, out);
      grow(&result->lo, &result->hi, k);
    }
    else
      far(k);
  }
}

#if defined(__x86_64__)
/**
 * pointKeys with a point's three axes in one register: pointKey's arithmetic (the product in
 * double, the range test on it, floor, + 2^15) on all three at once, so the same keys.
 */
template <unsigned kClasses, class Far>
__attribute__((target("avx2"))) void pointKeysAvx2(const octomap::point3d* points, std::size_t n, double factor,
                                                   const octomap::OcTreeKey& origin, long reach,
                                                   octomap::OcTreeKey* out[kClasses], PointKeysOut* result,
                                                   const Far& far)
{
  const __m256d scale = _mm256_set1_pd(factor);
  const __m256d low = _mm256_set1_pd(-32768.), high = _mm256_set1_pd(32768.);
  const __m128i half = _mm_set1_epi32(32768);
  // |k - origin| <= reach on every axis; the fourth lane (z's neighbour, 0 -> key 2^15) passes.
  const __m128i key_origin = _mm_setr_epi32(origin[0], origin[1], origin[2], 32768);
  const __m128i reach_v = _mm_set1_epi32(int(std::min(reach, long(1) << 20)));
  __m128i lo = _mm_cvtsi64_si128(std::int64_t(packKey(result->lo)));
  __m128i hi = _mm_cvtsi64_si128(std::int64_t(packKey(result->hi)));
  std::uint64_t previous = ~std::uint64_t(0);
  for (std::size_t j = 0; j < n; ++j)
  {
    const float* p = &points[j](0);
    // x, y then z: 12 bytes, no read past the point (the cloud's last one ends its buffer).
    const __m128 xyz = _mm_movelh_ps(_mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(p))), _mm_load_ss(p + 2));
    const __m256d scaled = _mm256_mul_pd(_mm256_cvtps_pd(xyz), scale);
    const __m256d in = _mm256_and_pd(_mm256_cmp_pd(scaled, low, _CMP_GE_OQ), _mm256_cmp_pd(scaled, high, _CMP_LT_OQ));
    if ((_mm256_movemask_pd(in) & 7) != 7)
    {
      ++result->skipped;
      continue;
    }
    const __m128i key32 = _mm_add_epi32(_mm256_cvttpd_epi32(_mm256_floor_pd(scaled)), half);
    const __m128i key16 = _mm_packus_epi32(key32, key32);  // in [0, 65535]: no saturation
    const std::uint64_t packed = std::uint64_t(_mm_cvtsi128_si64(key16)) & 0xffffffffffffull;
    const octomap::OcTreeKey k = unpackKey(packed);
    const __m128i distance = _mm_abs_epi32(_mm_sub_epi32(key32, key_origin));
    if (_mm_movemask_epi8(_mm_cmpgt_epi32(distance, reach_v)) == 0)
    {
      putNear<kClasses>(k, packed, &previous, out);
      lo = _mm_min_epu16(lo, key16);
      hi = _mm_max_epu16(hi, key16);
    }
    else
      far(k);
  }
  result->lo = unpackKey(std::uint64_t(_mm_cvtsi128_si64(lo)) & 0xffffffffffffull);
  result->hi = unpackKey(std::uint64_t(_mm_cvtsi128_si64(hi)) & 0xffffffffffffull);
}
#endif
}  // namespace keys_detail

/**
 * Keys of points[0, n): those within reach voxels of origin on every axis ("near") to
 * out[slabClass(key)] (a near key equal to the one before dropped: dedupe would drop it anyway,
 * and neighbouring pixels of a row mostly share a voxel), growing result->lo/hi; the others to
 * far(key) (not in result->lo/hi); points without a key (NaN, inf, outside the key range) counted in result->skipped.
 * With AVX2 where the CPU has it. Advances out[c] past what it wrote.
 */
template <unsigned kClasses, class Far>
void pointKeys(const octomap::point3d* points, std::size_t n, double factor, const octomap::OcTreeKey& origin,
               long reach, octomap::OcTreeKey* out[kClasses], PointKeysOut* result, const Far& far)
{
#if defined(__x86_64__)
  if (useAvx2())
    return keys_detail::pointKeysAvx2<kClasses>(points, n, factor, origin, reach, out, result, far);
#endif
  keys_detail::pointKeysScalar<kClasses>(points, n, factor, origin, reach, out, result, far);
}

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_POINT_KEYS_H
