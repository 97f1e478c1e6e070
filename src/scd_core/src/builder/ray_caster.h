/**
 * @file ray_caster.h
 * @brief OctoMap's voxel traversal (OcTreeBaseImpl::computeRayKeys, Amanatides & Woo), with the
 *        ray cut to a key box analytically (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_RAY_CASTER_H
#define SCD_CORE_BUILDER_RAY_CASTER_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <octomap/OcTree.h>

namespace spatial_change_detection
{
namespace builder
{
/** An inclusive box of keys plus its metric outer border (voxel faces). */
struct KeyBox
{
  octomap::OcTreeKey lo, hi;
  double min_m[3], max_m[3];

  /** The box of all voxels whose centres/corners span [lo_key, hi_key]. */
  static KeyBox fromKeys(const octomap::OcTree& tree, const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi)
  {
    KeyBox b;
    b.lo = lo;
    b.hi = hi;
    const double half = 0.5 * tree.getResolution();
    for (unsigned i = 0; i < 3; ++i)
    {
      b.min_m[i] = tree.keyToCoord(lo[i]) - half;
      b.max_m[i] = tree.keyToCoord(hi[i]) + half;
    }
    return b;
  }
  bool contains(const octomap::OcTreeKey& k) const
  {
    return k[0] >= lo[0] && k[0] <= hi[0] && k[1] >= lo[1] && k[1] <= hi[1] && k[2] >= lo[2] && k[2] <= hi[2];
  }
};

/**
 * Where the segment origin + t*dir, t in [0, length], is inside the metric box.
 * @return false if it misses the box.
 */
inline bool clipToBox(const KeyBox& box, const octomap::point3d& origin, const octomap::point3d& dir, double length,
                      double* t0, double* t1)
{
  double lo = 0., hi = length;
  for (unsigned i = 0; i < 3; ++i)
  {
    if (dir(i) == 0.f)
    {
      if (origin(i) < box.min_m[i] || origin(i) > box.max_m[i])
        return false;
      continue;
    }
    double a = (box.min_m[i] - origin(i)) / dir(i);
    double b = (box.max_m[i] - origin(i)) / dir(i);
    if (a > b)
      std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
  }
  *t0 = lo;
  *t1 = hi;
  return lo <= hi;
}

/**
 * Where the grid of marks lives: voxel (x, y, z) has index x*strides[0] + y*strides[1] +
 * z*strides[2] relative to the origin's index. Lets the traversal step an index, not a key.
 */
struct GridStrides
{
  std::int64_t strides[3];
  std::int64_t origin_index;
};

/** One ray's traversal state between steps: index only, no key (the marks give the key back). */
struct RayWalk
{
  double t[3];              // exit distance of the current voxel per axis
  double d[3];              // distance between voxel borders per axis
  std::int64_t s[3];        // index step per axis
  std::int64_t index;       // current voxel
  std::int64_t end_index;   // the ray's end voxel (the traversal stops there); -1: outside the grid
  double length;            // liboctomap's stop: the next voxel ends beyond the end point
  double exit;              // the next voxel starts outside the box (== length when uncropped)
  std::int64_t safe_steps;  // steps that surely end neither test of stepWalk (see beginRay)
};

/**
 * Starts the traversal OcTree::computeRayKeys(origin, end) does (the origin's voxel and every
 * voxel the segment crosses, without the end voxel), skipping the part before the box in O(1)
 * (same voxels up to floating-point ties at voxel corners). w->index is the first voxel. Voxels
 * are not tested against the box here: ties at its faces can give a voxel just outside, which the
 * caller drops when it turns indices back into keys. clip = false: the caller knows the segment
 * lies inside the box with room to spare (clipToBox would give [0, length]), and its divisions
 * are saved.
 * @return kNoVoxel, kFirstVoxelOnly, or kMoreVoxels (then *w is ready for stepWalk)
 */
enum RayStart
{
  kNoVoxel = 0,
  kFirstVoxelOnly = 1,
  kMoreVoxels = 2,
};
inline RayStart beginRay(const octomap::OcTree& tree, const octomap::point3d& origin,
                         const octomap::OcTreeKey& key_origin, const octomap::point3d& end,
                         const octomap::OcTreeKey& key_end, std::int64_t end_index, const KeyBox& box,
                         bool clip, const GridStrides& grid, RayWalk* w)
{
  if (key_origin == key_end)
    return kNoVoxel;
  octomap::point3d direction = end - origin;
  const float length = float(direction.norm());
  direction /= length;
  double t_enter = 0., t_exit = length;
  if (clip && !clipToBox(box, origin, direction, length, &t_enter, &t_exit))
    return kNoVoxel;

  const double resolution = tree.getResolution();
  int step[3];
  octomap::OcTreeKey key = key_origin;
  std::int64_t index = grid.origin_index;
  for (unsigned i = 0; i < 3; ++i)
  {
    step[i] = direction(i) > 0.f ? 1 : (direction(i) < 0.f ? -1 : 0);
    w->s[i] = step[i] * grid.strides[i];
    if (step[i] != 0)
    {
      // Same arithmetic as liboctomap so the same voxels come out.
      double border = tree.keyToCoord(key[i]);
      border += float(step[i] * resolution * 0.5);
      w->t[i] = (border - origin(i)) / direction(i);
      w->d[i] = resolution / std::fabs(direction(i));
    }
    else
    {
      w->t[i] = std::numeric_limits<double>::max();
      w->d[i] = std::numeric_limits<double>::max();
    }
  }

  bool jumped = false;
  for (unsigned i = 0; i < 3; ++i)
  {
    if (step[i] != 0 && w->t[i] < t_enter)
    {
      // Number of voxel borders on this axis the ray crosses before entering the box.
      const double n = std::floor((t_enter - w->t[i]) / w->d[i]) + 1.;
      key[i] = octomap::key_type(int(key[i]) + step[i] * int(n));
      index += w->s[i] * std::int64_t(n);
      w->t[i] += n * w->d[i];
      jumped = true;
    }
  }
  const double t_min = std::min(std::min(w->t[0], w->t[1]), w->t[2]);
  if (jumped && (key == key_end || t_min > length))
    return kNoVoxel;
  w->index = index;
  w->end_index = end_index;
  w->length = length;
  w->exit = t_exit;
  // The walk ends where it reaches the end voxel, or when the new voxel ends beyond the stop point
  // (the end point, or where the ray leaves the box), i.e. holds it up to rounding far below a
  // voxel. Each step moves one key axis by one, monotonically, so neither can happen before the
  // walk is within a voxel or two of the stop point's voxel on each axis: at least
  // sum |stop - key| - 6 steps. Those steps can skip the tests.
  const octomap::OcTreeKey key_stop = tree.coordToKey(origin + direction * float(std::min(double(length), t_exit)));
  w->safe_steps = -8;
  for (unsigned i = 0; i < 3; ++i)
    w->safe_steps += std::abs(int(key_stop[i]) - int(key[i]));
  // Else the next voxel starts outside the box (or after the end point).
  return t_min <= t_exit ? kMoreVoxels : kFirstVoxelOnly;
}

/**
 * One step of liboctomap's loop: the same comparisons in the same tie order (x only if strictly
 * smallest, then y, else z), so the same voxels; no end tests (stepWalk adds them).
 */
inline void stepOnly(RayWalk& w)
{
  double& tx = w.t[0];
  double& ty = w.t[1];
  double& tz = w.t[2];
  if (tx < ty)
  {
    if (tx < tz)
    {
      w.index += w.s[0];
      tx += w.d[0];
    }
    else
    {
      w.index += w.s[2];
      tz += w.d[2];
    }
  }
  else if (ty < tz)
  {
    w.index += w.s[1];
    ty += w.d[1];
  }
  else
  {
    w.index += w.s[2];
    tz += w.d[2];
  }
}

/**
 * stepOnly, then the end tests. Calls visit(index) for the new voxel if it is on the ray.
 * @return false when the walk is over
 */
template <class Visit>
inline bool stepWalk(RayWalk& w, Visit& visit)
{
  stepOnly(w);
  const double t_min = std::min(std::min(w.t[0], w.t[1]), w.t[2]);
  if (__builtin_expect((w.index == w.end_index) | (t_min > w.exit), 0))
  {
    if (w.index != w.end_index && t_min <= w.length)
      visit(w.index);  // the last voxel inside the box
    return false;
  }
  visit(w.index);
  return true;
}

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_RAY_CASTER_H
