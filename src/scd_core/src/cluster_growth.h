// Internal: continuing clusters over surface the other recording never saw.
#ifndef SCD_CORE_SRC_CLUSTER_GROWTH_H
#define SCD_CORE_SRC_CLUSTER_GROWTH_H

#include <cstddef>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/bounding_box.h"
#include "scd_core/cell.h"
#include "scd_core/compact_octree.h"
#include "scd_core/types.h"

namespace spatial_change_detection
{
/**
 * Continues the clusters (*clusters)[first..] (one kind, standing in `own`) over the surface next
 * to them that `own` classifies occupied and `other` does not know (no leaf, or one between the
 * probability margins), at most max_voxels steps (26-neighbours) from their cells. All clusters
 * grow a layer at a time and a cell goes to the first that reaches it: clusters are never joined.
 * Grown cells are leaves of `own`, inside clip if one is given; a cluster that grew is rebuilt
 * (makeCluster), the others are left as they are. max_voxels <= 0: nothing changes.
 */
void growIntoUnseen(std::vector<Cluster>* clusters, std::size_t first, const octomap::OcTree& own,
                    const octomap::OcTree& other, const EvidenceRule& rule, int max_voxels, const BoundingBox* clip);
void growIntoUnseen(std::vector<Cluster>* clusters, std::size_t first, const CompactOcTree& own,
                    const CompactOcTree& other, const EvidenceRule& rule, int max_voxels, const BoundingBox* clip);

}  // namespace spatial_change_detection

#endif
