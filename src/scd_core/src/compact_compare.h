// Internal: the `fast` walks (algorithm_fast.cpp) on compact trees, for the compact detection path.
#ifndef SCD_CORE_SRC_COMPACT_COMPARE_H
#define SCD_CORE_SRC_COMPACT_COMPARE_H

#include <vector>

#include "scd_core/algorithm.h"
#include "scd_core/compact_octree.h"

namespace spatial_change_detection
{
/// FastAlgorithm(num_threads).ratioContradictedBoth on compact trees: the same cells.
void compactRatioContradictedBoth(const CompactOcTree& model, const CompactOcTree& target, const BoundingBox* clip,
                                  const EvidenceRule& rule, double exceeding_ratio, double missing_ratio,
                                  int num_threads, std::vector<Cell>* exceeding, std::vector<Cell>* missing);

/// FastAlgorithm's occupiedNearby on a compact tree.
std::vector<bool> compactOccupiedNearby(const std::vector<Cell>& queries, const CompactOcTree& other, int ring_voxels);

}  // namespace spatial_change_detection

#endif
