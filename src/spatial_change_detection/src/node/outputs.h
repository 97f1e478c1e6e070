// detector_node's outputs: InconsistencyArray and RViz markers from a core result.
#ifndef SPATIAL_CHANGE_DETECTION_NODE_OUTPUTS_H
#define SPATIAL_CHANGE_DETECTION_NODE_OUTPUTS_H

#include <string>
#include <vector>

#include <scd_msgs/InconsistencyArray.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include "scd_core/detection.h"

namespace spatial_change_detection
{
struct CycleInfo
{
  std_msgs::Header header;  ///< the target's frame and stamp
  bool regions_mode = false;
  std::string model_id, target_id;
  double resolution_m = 0.0;
  DetectionConfig config;
};

scd_msgs::InconsistencyArray toMsg(const DetectionResult& result, const CycleInfo& info);

/**
 * Markers (all in info.header's frame), one namespace each: "cells" (CUBE_LISTs per cluster and
 * cell size, hot red->yellow for exceeding, cold blue->green for missing), "labels" (centroid
 * text), "searchable" (wire box), "regions" (green free / red occupied translucent boxes).
 * Starts with a DELETEALL so stale clusters vanish.
 */
visualization_msgs::MarkerArray makeMarkers(const DetectionResult& result, const CycleInfo& info,
                                            const std::vector<Region>& regions);

}  // namespace spatial_change_detection

#endif
