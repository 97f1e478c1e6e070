#include "spatial_change_detection/builder/cloud_conversion.h"

#include "scd_core/builder/packed_cloud.h"

namespace spatial_change_detection
{
namespace builder
{
octomath::Pose6D toPose(const geometry_msgs::Transform& t)
{
  return poseOf(t);
}

void cloudToPoints(const sensor_msgs::PointCloud2& cloud, const octomath::Pose6D& sensor_to_map,
                   octomap::Pointcloud* out)
{
  packedCloudToPoints(packedCloudOf(cloud), sensor_to_map, out);
}

}  // namespace builder
}  // namespace spatial_change_detection
