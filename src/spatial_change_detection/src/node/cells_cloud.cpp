#include "cells_cloud.h"

#include <cstdint>

#include <sensor_msgs/point_cloud2_iterator.h>

namespace spatial_change_detection
{
sensor_msgs::PointCloud2 toCloud(const std::vector<CellPoint>& points, const std_msgs::Header& header)
{
  sensor_msgs::PointCloud2 cloud;
  cloud.header = header;
  sensor_msgs::PointCloud2Modifier modifier(cloud);
  // rgb as FLOAT32 holding the packed bytes: the layout pcl::toROSMsg gives PointXYZRGB, which RViz's
  // RGB8 colouring and pcl::fromROSMsg expect.
  modifier.setPointCloud2Fields(7, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                                "z", 1, sensor_msgs::PointField::FLOAT32, "rgb", 1, sensor_msgs::PointField::FLOAT32,
                                "kind", 1, sensor_msgs::PointField::UINT8, "cluster", 1,
                                sensor_msgs::PointField::UINT32, "size_m", 1, sensor_msgs::PointField::FLOAT32);
  modifier.resize(points.size());
  cloud.height = 1;
  cloud.width = static_cast<uint32_t>(points.size());
  cloud.is_dense = true;
  sensor_msgs::PointCloud2Iterator<float> x(cloud, "x"), y(cloud, "y"), z(cloud, "z"), size(cloud, "size_m");
  sensor_msgs::PointCloud2Iterator<uint32_t> rgb(cloud, "rgb"), cluster(cloud, "cluster");  // rgb: raw bits
  sensor_msgs::PointCloud2Iterator<uint8_t> kind(cloud, "kind");
  for (const CellPoint& p : points)
  {
    *x = static_cast<float>(p.center[0]);
    *y = static_cast<float>(p.center[1]);
    *z = static_cast<float>(p.center[2]);
    *rgb = kindRgb(p.kind);
    *kind = kindCode(p.kind);
    *cluster = p.cluster;
    *size = static_cast<float>(p.size_m);
    ++x, ++y, ++z, ++rgb, ++kind, ++cluster, ++size;
  }
  return cloud;
}

}  // namespace spatial_change_detection
