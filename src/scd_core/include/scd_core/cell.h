/**
 * @file cell.h
 * @brief Octree cells (leaves, or parts of leaves clipped to a box) addressed on the key grid,
 *        and the traversals both algorithms share. ROS-free.
 */
#ifndef SCD_CORE_CELL_H
#define SCD_CORE_CELL_H

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/bounding_box.h"

namespace spatial_change_detection
{
/// Depth of every liboctomap tree; finest leaves live there.
constexpr int kMaxDepth = 16;

/**
 * An aligned cube of the octree grid: at depth d, index[i] in [0, 2^d) counts cubes of edge
 * resolution * 2^(16-d) along axis i, starting at OctoMap's key 0. Two trees of the same
 * resolution share this grid, so cells of different trees and sizes either nest or are disjoint.
 */
struct Cell
{
  std::array<std::uint32_t, 3> index{ { 0, 0, 0 } };
  int depth = kMaxDepth;
  bool occupied = false;  ///< the tree's own classification (log-odds >= its occupancy threshold)
  float log_odds = 0.0f;  ///< the leaf's occupancy log-odds (clipped parts keep the leaf's)

  /// Packed (depth, index) for hashing; unique per cube.
  std::uint64_t id() const;
  /// The cube in metres for a tree of this resolution [m].
  BoundingBox box(double resolution) const;
  /// Edge length [m].
  double size(double resolution) const;
  /// Key of the cube's lowest finest voxel.
  octomap::OcTreeKey minKey() const;
  /// One of the 8 children (child bit 0: +x, 1: +y, 2: +z); requires depth < kMaxDepth.
  Cell child(int pos) const;
};

// Inline: the traversals call these once per visited node.
inline std::uint64_t Cell::id() const
{
  return (static_cast<std::uint64_t>(depth) << 48) | (static_cast<std::uint64_t>(index[0]) << 32) |
         (static_cast<std::uint64_t>(index[1]) << 16) | static_cast<std::uint64_t>(index[2]);
}

inline octomap::OcTreeKey Cell::minKey() const
{
  const unsigned shift = kMaxDepth - depth;
  return octomap::OcTreeKey(static_cast<octomap::key_type>(index[0] << shift),
                            static_cast<octomap::key_type>(index[1] << shift),
                            static_cast<octomap::key_type>(index[2] << shift));
}

inline Cell Cell::child(int pos) const
{
  Cell out = *this;
  out.depth = depth + 1;
  for (int i = 0; i < 3; ++i)
    out.index[i] = (index[i] << 1) | ((pos >> i) & 1);
  return out;
}

/// Total order used for deterministic output: depth, then z, y, x index.
bool operator<(const Cell& a, const Cell& b);
bool operator==(const Cell& a, const Cell& b);

/// What a leaf says about its space, after the probability margins.
enum class Evidence
{
  Free,      ///< classified free, probability <= the free maximum
  Occupied,  ///< classified occupied, probability >= the occupied minimum
  None       ///< between the margins: treated as unknown
};

/**
 * The probability margins of DetectionConfig (free_max_probability, occupied_min_probability) as
 * log-odds, applied on top of the tree's own free/occupied classification. The default rule
 * (no margins) takes every leaf as the tree classifies it, as SPEC §3 does.
 */
struct EvidenceRule
{
  float free_max_log_odds = std::numeric_limits<float>::infinity();
  float occupied_min_log_odds = -std::numeric_limits<float>::infinity();

  /// From probabilities in [0, 1] (1 and 0 = no margin).
  static EvidenceRule fromProbabilities(double free_max_probability, double occupied_min_probability);
  Evidence classify(bool occupied, float log_odds) const
  {
    if (occupied)
      return log_odds >= occupied_min_log_odds ? Evidence::Occupied : Evidence::None;
    return log_odds <= free_max_log_odds ? Evidence::Free : Evidence::None;
  }
  Evidence classify(const Cell& leaf) const { return classify(leaf.occupied, leaf.log_odds); }
};

using CellVisitor = std::function<void(const Cell&)>;

/**
 * Visits every leaf of `tree` (free and occupied) whose box overlaps `clip`, or every leaf if
 * clip is null, descending only into nodes that overlap. Leaves are reported whole.
 */
void forEachLeaf(const octomap::OcTree& tree, const BoundingBox* clip, const CellVisitor& visit);

/**
 * Cuts a cell to a box: the cell itself if inside, nothing if disjoint, else its children
 * recursively; a finest voxel straddling the boundary is kept if its centre is inside.
 * Output cells keep the input's occupancy.
 */
void clipCell(const Cell& cell, const BoundingBox& clip, double resolution, std::vector<Cell>* out);

/**
 * The leaves of `tree` that are evidence of occupied space under `rule`, overlapping `clip` (all
 * if null), clipped to it, sorted.
 */
std::vector<Cell> occupiedCells(const octomap::OcTree& tree, const BoundingBox* clip, const EvidenceRule& rule = {});

}  // namespace spatial_change_detection

#endif  // SCD_CORE_CELL_H
