/**
 * @file detection.h
 * @brief The detector's entry points (SPEC §3): octree vs octree (mode 1) and regions vs octree
 *        (mode 2), with clustering and the volume filter. ROS-free.
 */
#ifndef SCD_CORE_DETECTION_H
#define SCD_CORE_DETECTION_H

#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/compact_octree.h"
#include "scd_core/detection_config.h"
#include "scd_core/types.h"

namespace spatial_change_detection
{
/**
 * Mode 1. Occupied target cells whose overlapping known model leaves are occupied in a fraction
 * <= exceeding_ratio are exceeding; occupied model cells vs target leaves likewise are missing.
 * Cells with no known leaf on the other side are skipped. With a searchable box, leaves are cut
 * to it. Both trees must have the same resolution (error otherwise); empty trees give nothing.
 */
DetectionResult detectOctreeChanges(const octomap::OcTree& model, const octomap::OcTree& target,
                                    const DetectionConfig& config);

/**
 * Mode 1 on compact trees (a fifth of the memory; readCompactOcTreeFile, CompactOcTree(OcTree)):
 * the same result as on the OcTrees they hold. Only the `fast` algorithm and no registration
 * (registration_max_shift_m 0): otherwise result.error says so.
 */
DetectionResult detectOctreeChanges(const CompactOcTree& model, const CompactOcTree& target,
                                    const DetectionConfig& config);

/**
 * Mode 2. For each region (cut to the searchable box if any), known = target leaves overlapping
 * it, occ = the occupied ones. Free region with occ/known > exceeding_ratio: its occupied cells
 * (cut to the region) are clustered and reported. Occupied region with occ/known < missing_ratio:
 * the region is reported missing. known == 0: no report. Error on an invalid region.
 */
DetectionResult detectRegionChanges(const std::vector<Region>& regions, const octomap::OcTree& target,
                                    const DetectionConfig& config);

/// @return empty if the region is usable, else why not (bad id, size <= 0 or non-finite, ...).
std::string validateRegion(const Region& region);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_DETECTION_H
