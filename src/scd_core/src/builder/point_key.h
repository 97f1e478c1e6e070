/**
 * @file point_key.h
 * @brief OcTree::coordToKeyChecked (max depth) inline (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_POINT_KEY_H
#define SCD_CORE_BUILDER_POINT_KEY_H

#include <octomap/OcTreeKey.h>
#include <octomap/octomap_types.h>

namespace spatial_change_detection
{
namespace builder
{
/**
 * OcTree::coordToKeyChecked (max depth) with its arithmetic, so the same keys: the library call
 * per axis and point was most of the time spent preparing a scan. Also false for NaN and inf.
 * @param factor  1 / resolution, computed as liboctomap does
 */
inline bool pointKey(double factor, const octomap::point3d& p, octomap::OcTreeKey* k)
{
  constexpr double kHalfRange = 32768.;  // tree_max_val at depth 16
  bool inside = true;
  for (unsigned i = 0; i < 3; ++i)
  {
    const double scaled = factor * double(p(i));
    // floor(scaled) in [-half, half) is scaled in [-half, half); NaN fails both.
    inside = inside && scaled >= -kHalfRange && scaled < kHalfRange;
    // floor without the library's general expansion: truncate, then one down for negative fractions.
    const int truncated = inside ? int(scaled) : 0;
    (*k)[i] = octomap::key_type(truncated - int(double(truncated) > scaled) + int(kHalfRange));
  }
  return inside;
}

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_POINT_KEY_H
