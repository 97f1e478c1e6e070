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

/** Index of the smallest of three (liboctomap's tie order). */
inline unsigned argMin(const double t[3])
{
  return t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
}

/**
 * Where the grid of marks lives: voxel (x, y, z) has index x*strides[0] + y*strides[1] +
 * z*strides[2] relative to the origin's index. Lets the traversal step an index, not a key.
 */
struct GridStrides
{
  std::int64_t strides[3];
  std::int64_t origin_index;
  std::int64_t end_index;  // of the ray's end voxel (the traversal stops there)
};

/**
 * The steps of castRay without a box: index only (no key, no per-step box test), the three
 * t_max in registers. Same comparisons in the same order as liboctomap's loop, so the same voxels.
 * @param t_max on entry the current voxel's exit distances; its smallest is <= length
 */
template <class Visit>
inline void traverseUncropped(const double t_max[3], const double t_delta[3], const std::int64_t index_step[3],
                              std::int64_t index, std::int64_t end_index, double length, Visit& visit)
{
  double tx = t_max[0], ty = t_max[1], tz = t_max[2];
  const double dx = t_delta[0], dy = t_delta[1], dz = t_delta[2];
  const std::int64_t sx = index_step[0], sy = index_step[1], sz = index_step[2];
  while (true)
  {
    // argMin's tie order: x only if strictly smallest, then y, else z.
    if (tx < ty)
    {
      if (tx < tz)
      {
        index += sx;
        tx += dx;
      }
      else
      {
        index += sz;
        tz += dz;
      }
    }
    else if (ty < tz)
    {
      index += sy;
      ty += dy;
    }
    else
    {
      index += sz;
      tz += dz;
    }
    if (index == end_index)
      return;
    if (std::min(std::min(tx, ty), tz) > length)
      return;  // liboctomap's test: the new voxel ends beyond the end point
    visit(index);
  }
}

/**
 * Calls visit(index) for each voxel OcTree::computeRayKeys(origin, end) would return that
 * lies in box: the origin's voxel and every voxel the segment crosses, without the end voxel. The
 * part of the ray before the box is skipped in O(1) (same voxels up to floating-point ties at
 * voxel corners); traversal stops when the ray leaves the box. kCheckBox = false skips the
 * per-voxel box test when the box is the whole key space.
 */
template <bool kCheckBox, class Visit>
inline void castRay(const octomap::OcTree& tree, const octomap::point3d& origin, const octomap::OcTreeKey& key_origin,
                    const octomap::point3d& end, const octomap::OcTreeKey& key_end, const KeyBox& box,
                    const GridStrides& grid, Visit&& visit)
{
  if (key_origin == key_end)
    return;
  octomap::point3d direction = end - origin;
  const float length = float(direction.norm());
  direction /= length;
  double t_enter = 0., t_exit = 0.;
  if (!clipToBox(box, origin, direction, length, &t_enter, &t_exit))
    return;

  const double resolution = tree.getResolution();
  int step[3];
  std::int64_t index_step[3];
  double t_max[3], t_delta[3];
  octomap::OcTreeKey key = key_origin;
  std::int64_t index = grid.origin_index;
  for (unsigned i = 0; i < 3; ++i)
  {
    step[i] = direction(i) > 0.f ? 1 : (direction(i) < 0.f ? -1 : 0);
    index_step[i] = step[i] * grid.strides[i];
    if (step[i] != 0)
    {
      // Same arithmetic as liboctomap so the same voxels come out.
      double border = tree.keyToCoord(key[i]);
      border += float(step[i] * resolution * 0.5);
      t_max[i] = (border - origin(i)) / direction(i);
      t_delta[i] = resolution / std::fabs(direction(i));
    }
    else
    {
      t_max[i] = std::numeric_limits<double>::max();
      t_delta[i] = std::numeric_limits<double>::max();
    }
  }

  bool jumped = false;
  for (unsigned i = 0; i < 3; ++i)
  {
    if (step[i] != 0 && t_max[i] < t_enter)
    {
      // Number of voxel borders on this axis the ray crosses before entering the box.
      const double n = std::floor((t_enter - t_max[i]) / t_delta[i]) + 1.;
      key[i] = octomap::key_type(int(key[i]) + step[i] * int(n));
      index += index_step[i] * std::int64_t(n);
      t_max[i] += n * t_delta[i];
      jumped = true;
    }
  }
  if (jumped && (key == key_end || std::min(std::min(t_max[0], t_max[1]), t_max[2]) > length))
    return;
  if (!kCheckBox || box.contains(key))
    visit(index);

  // dim: the axis of the current voxel's exit; carried over so each step computes it once.
  unsigned dim = argMin(t_max);
  if (!kCheckBox)
  {
    // Uncropped, t_exit == length, so after this first test the loop only needs liboctomap's own.
    if (t_max[dim] <= t_exit)
      traverseUncropped(t_max, t_delta, index_step, index, grid.end_index, length, visit);
    return;
  }
  while (true)
  {
    if (t_max[dim] > t_exit)
      return;  // the next voxel starts outside the box (or after the end point)
    key[dim] = octomap::key_type(int(key[dim]) + step[dim]);
    index += index_step[dim];
    t_max[dim] += t_delta[dim];
    if (index == grid.end_index)
      return;
    dim = argMin(t_max);
    if (t_max[dim] > length)
      return;  // liboctomap's test: the new voxel ends beyond the end point
    if (box.contains(key))
      visit(index);
  }
}

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_RAY_CASTER_H
