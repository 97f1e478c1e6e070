/**
 * @file visibility.h
 * @brief Line-of-sight test: was a cell observable from a sensor position, given a tree? ROS-free.
 */
#ifndef SCD_CORE_VISIBILITY_H
#define SCD_CORE_VISIBILITY_H

#include <array>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/cell.h"
#include "scd_core/compact_octree.h"

namespace spatial_change_detection
{
/// Blockers this close to the cell (in voxels, Chebyshev, beyond the cell's own half size) do not
/// hide it: the line of sight to a surface cell grazes the surface's own neighbouring cells.
constexpr int kVisibilityNearVoxels = 2;

/**
 * The cells of `cells` (on `tree`'s grid) that a straight line from at least one of `viewpoints`
 * [m, tree frame] reaches without passing an occupied leaf of `tree` (Evidence::Occupied under
 * `rule`) farther than kVisibilityNearVoxels from the cell. A tree that claims a cell free while
 * its own surfaces hide the cell from every sensor position got that claim from rays grazing
 * past the occluder, not from looking at the cell. Viewpoints outside the tree's key range are
 * skipped; with no usable viewpoint every cell is kept.
 */
std::vector<Cell> visibleCells(std::vector<Cell> cells, const octomap::OcTree& tree,
                               const std::vector<std::array<double, 3>>& viewpoints, const EvidenceRule& rule);
/// The same on a compact tree: the same cells as on the OcTree it was read from.
std::vector<Cell> visibleCells(std::vector<Cell> cells, const CompactOcTree& tree,
                               const std::vector<std::array<double, 3>>& viewpoints, const EvidenceRule& rule);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_VISIBILITY_H
