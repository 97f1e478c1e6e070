// Internal: turning groups of cells into reported clusters (statistics, filter, order).
#ifndef SCD_CORE_SRC_CLUSTERS_H
#define SCD_CORE_SRC_CLUSTERS_H

#include <cstddef>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/algorithm.h"
#include "scd_core/compact_octree.h"
#include "scd_core/detection_config.h"
#include "scd_core/types.h"

namespace spatial_change_detection
{
/**
 * Connected components of the cells (pairwise disjoint, one grid) under the neighbour rule
 * (touch or overlap on every axis, corners included), by union-find over cell ids: near-linear.
 * Each component lists indices into cells. The `fast` algorithm's clustering.
 */
std::vector<std::vector<std::size_t>> connectedComponents(const std::vector<Cell>& cells);

/// Cluster from cells (sorted here so that sums, hence results, do not depend on the algorithm).
Cluster makeCluster(Kind kind, std::vector<Cell> cells, double resolution);

/// True if the cluster passes the config's size filters: summed volume >= volume_threshold_m3
/// (SPEC), largest side of its bounds >= min_extent_m, second-largest >= min_width_m and
/// >= min_cells leaf-size voxels.
bool bigEnough(const Cluster& cluster, double resolution, const DetectionConfig& config);

/// Clusters `cells` with `algorithm`, keeps those bigEnough() for the config, appends to out.
void clusterAndFilter(const DetectionAlgorithm& algorithm, Kind kind, const std::vector<Cell>& cells,
                      double resolution, const DetectionConfig& config, std::vector<Cluster>* out);

/**
 * Sets cluster->center to the centre of the object's estimated extent (DetectionConfig::
 * extent_center): the middle of the cluster's bounds, except that with `own` and `other` trees
 * (octree mode) the bottom goes down to the support: below each lowest cell, through cells `own`
 * classifies occupied, at most max_steps voxels, the first cell both trees classify occupied;
 * the most common such cell (the highest on ties) is the bottom's voxel.
 */
void setExtentCenter(Cluster* cluster, double resolution, const octomap::OcTree* own, const octomap::OcTree* other,
                     int max_steps);
void setExtentCenter(Cluster* cluster, double resolution, const CompactOcTree* own, const CompactOcTree* other,
                     int max_steps);
/**
 * Regions mode, an exceeding cluster in a free region whose floor is at floor_z [m]: the middle
 * of the bounds, except that the bottom goes down to the support, as setExtentCenter's, with the
 * support the first voxel (through voxels `target` classifies occupied, at most max_steps) whose
 * centre lies below the region's floor: the region ends short of the shelf or floor under it, and
 * its inside, shrunk by the tolerance, shorter still.
 */
void setRegionExtentCenter(Cluster* cluster, double resolution, const octomap::OcTree& target, double floor_z,
                           int max_steps);
/// Regions mode without a tree: the middle of the bounds.
inline void setExtentCenter(Cluster* cluster, double resolution, std::nullptr_t, std::nullptr_t, int max_steps)
{
  setExtentCenter(cluster, resolution, static_cast<const octomap::OcTree*>(nullptr), nullptr, max_steps);
}

/// Exceeding first, then missing; by volume (largest first), then centre x, y, z, then region id.
void sortClusters(std::vector<Cluster>* clusters);

}  // namespace spatial_change_detection

#endif
