/**
 * @file depth_to_points.h
 * @brief Depth image -> 3D points with a pinhole model (what depth_image_proc/point_cloud_xyz does).
 *        ROS-free.
 */
#ifndef SCD_CORE_BUILDER_DEPTH_TO_POINTS_H
#define SCD_CORE_BUILDER_DEPTH_TO_POINTS_H

#include <cstddef>
#include <cstdint>

#include <octomap/Pointcloud.h>

namespace spatial_change_detection
{
namespace builder
{
/** Pinhole intrinsics from a camera_info K matrix (fx = K[0], cx = K[2], fy = K[4], cy = K[5]) [px]. */
struct PinholeIntrinsics
{
  int width = 0, height = 0;  ///< image size [px]
  double fx = 0., fy = 0.;    ///< focal lengths [px]
  double cx = 0., cy = 0.;    ///< principal point [px]
  /** @throws std::invalid_argument unless the size is positive and fx, fy > 0, all finite. */
  void validate() const;
};

/**
 * Converts a 16UC1 depth image in millimetres (OpenNI's raw depth) to points in the camera's
 * optical frame (z forward, x right, y down) [m]. Pixels with 0 (no return) are skipped, as
 * depth_image_proc turns them into NaN, which the integrator ignores.
 * @param data        row-major pixels
 * @param step_bytes  bytes per row (>= width * 2)
 * @param stride      use every stride-th pixel in both directions (1 = all)
 * @param out         cleared, then filled
 * @throws std::invalid_argument on bad intrinsics, step or stride.
 */
void depthMmToPoints(const std::uint16_t* data, std::size_t step_bytes, const PinholeIntrinsics& k, int stride,
                     octomap::Pointcloud* out);

/** The same for 32FC1 depth in metres; NaN, inf and <= 0 are skipped. */
void depthMToPoints(const float* data, std::size_t step_bytes, const PinholeIntrinsics& k, int stride,
                    octomap::Pointcloud* out);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_DEPTH_TO_POINTS_H
