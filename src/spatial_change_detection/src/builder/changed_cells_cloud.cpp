#include "spatial_change_detection/builder/changed_cells_cloud.h"

#include <sensor_msgs/point_cloud2_iterator.h>

namespace spatial_change_detection
{
namespace builder
{
sensor_msgs::PointCloud2 changedCellsCloud(const std::vector<CellChange>& changes, const octomap::OcTree& tree,
                                           const std::string& frame_id, const ros::Time& stamp)
{
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = frame_id;
  cloud.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier modifier(cloud);
  modifier.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                                "z", 1, sensor_msgs::PointField::FLOAT32, "occupied", 1,
                                sensor_msgs::PointField::FLOAT32);
  modifier.resize(changes.size());
  cloud.is_dense = true;  // voxel centres: never NaN
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z"), occupied(cloud, "occupied");
  for (const CellChange& c : changes)
  {
    const octomap::point3d p = tree.keyToCoord(c.key);
    *x = p.x();
    *y = p.y();
    *z = p.z();
    *occupied = c.occupied ? 1.f : 0.f;
    ++x, ++y, ++z, ++occupied;
  }
  return cloud;
}

}  // namespace builder
}  // namespace spatial_change_detection
