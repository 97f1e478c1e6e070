/**
 * @file cloud_conversion.h
 * @brief sensor_msgs/PointCloud2 (+ its transform) -> points in the map frame for the integrator
 *        (message adapters over scd_core's packed_cloud.h, which the build_octree CLI uses too).
 */
#ifndef SPATIAL_CHANGE_DETECTION_BUILDER_CLOUD_CONVERSION_H
#define SPATIAL_CHANGE_DETECTION_BUILDER_CLOUD_CONVERSION_H

#include <geometry_msgs/TransformStamped.h>
#include <octomap/Pointcloud.h>
#include <octomap/math/Pose6D.h>
#include <sensor_msgs/PointCloud2.h>

namespace spatial_change_detection
{
namespace builder
{
/** The transform as an OctoMap pose (translation [m], rotation). */
octomath::Pose6D toPose(const geometry_msgs::Transform& t);

/**
 * Copies the x, y, z fields of any PointCloud2 (organised or not, XYZ or XYZRGB, ...) into out,
 * transformed by sensor_to_map; NaN points are kept (the integrator skips them).
 * @throws std::invalid_argument if x, y or z is missing or not FLOAT32, the cloud is big-endian, or the
 *         data is too short.
 */
void cloudToPoints(const sensor_msgs::PointCloud2& cloud, const octomath::Pose6D& sensor_to_map,
                   octomap::Pointcloud* out);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_BUILDER_CLOUD_CONVERSION_H
