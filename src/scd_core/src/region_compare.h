// Internal: the `fast` ratio walk limited to the leaves overlapping a box (incremental cycles).
#ifndef SCD_CORE_SRC_REGION_COMPARE_H
#define SCD_CORE_SRC_REGION_COMPARE_H

#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/bounding_box.h"
#include "scd_core/cell.h"

namespace spatial_change_detection
{
/**
 * DetectionAlgorithm::ratioContradicted restricted to the leaves of `tree` overlapping `region`:
 * each such leaf is taken whole (cut to `clip` only, as the full comparison cuts it), so the cells
 * are exactly those of the full comparison that come from these leaves.
 */
std::vector<Cell> ratioContradictedNear(const octomap::OcTree& tree, const octomap::OcTree& other,
                                        const BoundingBox* clip, const BoundingBox& region, const EvidenceRule& rule,
                                        double ratio);

}  // namespace spatial_change_detection

#endif
