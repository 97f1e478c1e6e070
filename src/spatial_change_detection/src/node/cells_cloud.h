// detector_node's inconsistent cells as a sensor_msgs/PointCloud2 (the points of cell_export.h).
#ifndef SPATIAL_CHANGE_DETECTION_NODE_CELLS_CLOUD_H
#define SPATIAL_CHANGE_DETECTION_NODE_CELLS_CLOUD_H

#include <vector>

#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>

#include "scd_core/cell_export.h"

namespace spatial_change_detection
{
/**
 * Fields x y z (FLOAT32) [m], rgb (FLOAT32 bits of packed 0x00RRGGBB, as PCL: red exceeding, blue missing),
 * kind (UINT8, 0 exceeding / 1 missing), cluster (UINT32, index in the InconsistencyArray),
 * size_m (FLOAT32, cell edge [m]); unorganised (height 1), dense.
 */
sensor_msgs::PointCloud2 toCloud(const std::vector<CellPoint>& points, const std_msgs::Header& header);

}  // namespace spatial_change_detection

#endif
