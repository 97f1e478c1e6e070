/**
 * @file octree_delta.h
 * @brief A map's change as data: the builder's nodes over the changed boxes, which a receiver
 *        holding the map before the change applies to get the map after it, node for node (same
 *        structure, same log-odds, inner nodes included) without the whole map. ROS-free.
 */
#ifndef SCD_CORE_OCTREE_DELTA_H
#define SCD_CORE_OCTREE_DELTA_H

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/builder/changed_bounds.h"

namespace spatial_change_detection
{
/**
 * Replacements of whole cells. Entry i is the sender's node at depths[i] holding keys[i]: a cell
 * of cell_depth, or the pruned leaf above it that holds the cell. Its subtree is node_counts[i]
 * nodes of log_odds / child_masks in pre-order (bit c of a mask: child c follows); 0 nodes: the
 * cell is unknown (no node) in the sender's map.
 */
struct OctreeDelta
{
  unsigned cell_depth = 0;
  std::vector<octomap::OcTreeKey> keys;
  std::vector<std::uint8_t> depths;
  std::vector<std::uint32_t> node_counts;
  std::vector<float> log_odds;
  std::vector<std::uint8_t> child_masks;
};

/// Cells of 16 x 16 x 16 leaves: a box's edge costs at most 15 leaves of overshoot per side.
constexpr unsigned kDeltaCellLevels = 4;

/**
 * The nodes of `tree` over every cell of depth tree depth - kDeltaCellLevels that meets one of
 * `boxes` (max-depth keys, inclusive): applied to the tree as it was before the changes the boxes
 * hold (ChangedBoundsTracker's contract), it gives `tree`.
 */
OctreeDelta extractDelta(const octomap::OcTree& tree, const std::vector<builder::KeyBounds>& boxes);

/**
 * extractDelta() that leaves out the cells whose nodes are those it sent last: a ray cast
 * through clamped free space touches every cell of its box, but changes few. Its receivers must
 * start from a full map published after the last reset() (one whose changes were not a delta).
 */
class DeltaEncoder
{
public:
  /// The delta since the previous extract(): the cells of `boxes` that differ from what it sent.
  OctreeDelta extract(const octomap::OcTree& tree, const std::vector<builder::KeyBounds>& boxes);
  /// A publication not sent as a delta (a full one): what receivers hold is unknown again.
  void reset() { sent_.clear(); }

private:
  struct Cell
  {
    std::uint8_t depth = 0;
    std::vector<float> log_odds;
    std::vector<std::uint8_t> child_masks;
  };
  std::unordered_map<std::uint64_t, Cell> sent_;  ///< by cell: the nodes the receivers hold there
};

/**
 * Replaces the delta's cells in `tree` with its nodes and updates the inner nodes above them (the
 * maximum of their children, as octomap keeps them).
 * @return false and *error (tree untouched) if the delta is malformed: arrays of unequal
 *         lengths, a depth beyond the cell depth or the tree's, node counts that do not match
 *         the masks, or a cell depth other than the tree's.
 */
bool applyDelta(const OctreeDelta& delta, octomap::OcTree* tree, std::string* error);

/**
 * Whether the trees hold the same nodes (keys, depths, log-odds, inner nodes included) in the
 * same structure; else *difference names the first one that differs.
 */
bool sameOcTree(const octomap::OcTree& a, const octomap::OcTree& b, std::string* difference);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_OCTREE_DELTA_H
