/**
 * @file changed_cells_cloud.h
 * @brief The voxels one integration changed, as a sensor_msgs/PointCloud2 (topic changed_cells).
 */
#ifndef SPATIAL_CHANGE_DETECTION_BUILDER_CHANGED_CELLS_CLOUD_H
#define SPATIAL_CHANGE_DETECTION_BUILDER_CHANGED_CELLS_CLOUD_H

#include <string>
#include <vector>

#include <octomap/OcTree.h>
#include <ros/time.h>
#include <sensor_msgs/PointCloud2.h>

#include "scd_core/builder/fast_integrator.h"

namespace spatial_change_detection
{
namespace builder
{
/**
 * One point per changed voxel: its centre (float32 x, y, z [m] in frame_id) and float32 `occupied`
 * (1: now occupied, 0: now free). Unordered (height 1), dense.
 */
sensor_msgs::PointCloud2 changedCellsCloud(const std::vector<CellChange>& changes, const octomap::OcTree& tree,
                                           const std::string& frame_id, const ros::Time& stamp);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_BUILDER_CHANGED_CELLS_CLOUD_H
