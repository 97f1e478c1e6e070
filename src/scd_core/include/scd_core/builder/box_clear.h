/**
 * @file box_clear.h
 * @brief Forgets an axis-aligned box of an OcTree (what ~clear_bbx does). ROS-free.
 */
#ifndef SCD_CORE_BUILDER_BOX_CLEAR_H
#define SCD_CORE_BUILDER_BOX_CLEAR_H

#include <cstddef>

#include <octomap/OcTree.h>

namespace spatial_change_detection
{
namespace builder
{
/**
 * Deletes every max-depth voxel the box touches (the voxels of the keys from coordToKey(min) to
 * coordToKey(max), as OcTree::begin_leafs_bbx visits them), so they read as unknown afterwards.
 * Pruned leaves crossing the box face are split first: nothing outside the box is lost. Inner
 * nodes are re-evaluated on the way back up.
 * @param min  lower corner in the tree's frame [m]
 * @param max  upper corner [m], max >= min on every axis (min == max: the one voxel holding it)
 * @return the number of max-depth voxels that were known and are now unknown
 * @throws std::invalid_argument if a corner is non-finite, outside the tree's coordinate range, or
 *         min > max on an axis (the message names the axis).
 */
std::size_t clearBox(octomap::OcTree& tree, const octomap::point3d& min, const octomap::point3d& max);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_BOX_CLEAR_H
