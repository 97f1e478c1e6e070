/**
 * @file occupancy_markers.h
 * @brief Occupied leaves as RViz cubes (octomap_server's occupied_cells_vis_array), since Debian
 *        has no OctoMap RViz plugin.
 */
#ifndef SPATIAL_CHANGE_DETECTION_BUILDER_OCCUPANCY_MARKERS_H
#define SPATIAL_CHANGE_DETECTION_BUILDER_OCCUPANCY_MARKERS_H

#include <string>

#include <octomap/OcTree.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

namespace spatial_change_detection
{
namespace builder
{
/** One CUBE_LIST per leaf depth (id = depth), coloured by height (blue low -> red high). */
visualization_msgs::MarkerArray occupiedCellMarkers(const octomap::OcTree& tree, const std::string& frame_id,
                                                    const ros::Time& stamp);
}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_BUILDER_OCCUPANCY_MARKERS_H
