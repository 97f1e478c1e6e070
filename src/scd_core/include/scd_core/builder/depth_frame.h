/**
 * @file depth_frame.h
 * @brief An organised depth frame (pinhole depth image + sensor pose) for FastIntegrator's
 *        projective integration. ROS-free.
 */
#ifndef SCD_CORE_BUILDER_DEPTH_FRAME_H
#define SCD_CORE_BUILDER_DEPTH_FRAME_H

#include <cstddef>

#include <octomap/octomap_types.h>

#include "scd_core/builder/depth_to_points.h"

namespace spatial_change_detection
{
namespace builder
{
/**
 * One depth image, as depth_image_proc's organised cloud carries it: pixel (u, v) at z-depth d is
 * the optical-frame point ((u - cx) d / fx, (v - cy) d / fy, d) (z forward, x right, y down).
 */
struct DepthFrame
{
  PinholeIntrinsics intrinsics;
  const float* depth_m = nullptr;  ///< row-major z-depths [m]; NaN, inf or <= 0 = no return
  std::size_t step_bytes = 0;      ///< bytes per row (>= width * 4)
  octomap::point3d origin;         ///< the optical centre in the tree's frame [m]
  /** Optical -> tree frame rotation, row-major: world = rotation * optical + origin. */
  double rotation[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };

  /** @throws std::invalid_argument on bad intrinsics, a null image, a short row step or a non-finite pose. */
  void validate() const;
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_DEPTH_FRAME_H
