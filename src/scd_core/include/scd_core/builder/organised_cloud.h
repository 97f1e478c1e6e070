/**
 * @file organised_cloud.h
 * @brief An organised cloud in a camera's optical frame (depth_image_proc's output) back to its
 *        depth image and pinhole intrinsics, for projective integration. ROS-free.
 */
#ifndef SCD_CORE_BUILDER_ORGANISED_CLOUD_H
#define SCD_CORE_BUILDER_ORGANISED_CLOUD_H

#include <string>
#include <vector>

#include <octomap/math/Pose6D.h>

#include "scd_core/builder/depth_frame.h"
#include "scd_core/builder/packed_cloud.h"

namespace spatial_change_detection
{
namespace builder
{
/**
 * Recovers the depth image (z of each point; NaN where the point is NaN or z <= 0) and the
 * intrinsics, fitted from the points themselves (x / z = (u - cx) / fx, y / z = (v - cy) / fy,
 * exact for depth_image_proc's clouds), so no camera_info is needed.
 * @param depth  the image's storage; frame->depth_m points into it
 * @param why    if not null and the result is false, why
 * @return false if the cloud is not organised (height 1), has fewer than 16 points with a return
 *         or spanning under 2 rows or columns, or is no pinhole image in its frame (fit residual
 *         above 0.05 px: not an optical frame, or a filtered or rectified-away cloud).
 * @throws std::invalid_argument as packedCloudToPoints does for a malformed cloud.
 */
bool organisedDepthFrame(const PackedCloud& cloud, const octomath::Pose6D& sensor_to_map, std::vector<float>* depth,
                         DepthFrame* frame, std::string* why = nullptr);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_ORGANISED_CLOUD_H
