#include "scd_core/visibility.h"

#include <algorithm>
#include <utility>

namespace spatial_change_detection
{
namespace
{
template <class Tree>
bool blocks(const Tree& tree, const octomap::OcTreeKey& key, const EvidenceRule& rule)
{
  const auto* node = tree.search(key);
  return node && rule.classify(tree.isNodeOccupied(node), node->getLogOdds()) == Evidence::Occupied;
}

/// Chebyshev distance in finest voxels from key to the cube of `cell`.
long voxelsOutside(const Cell& cell, const octomap::OcTreeKey& key)
{
  const octomap::OcTreeKey lo = cell.minKey();
  const long span = 1L << (kMaxDepth - cell.depth);
  long d = 0;
  for (int i = 0; i < 3; ++i)
  {
    const long k = key[i], a = lo[i], b = a + span - 1;
    d = std::max(d, k < a ? a - k : (k > b ? k - b : 0L));
  }
  return d;
}

template <class Tree>
bool seenFrom(const Tree& tree, const octomap::point3d& origin, const Cell& cell, const EvidenceRule& rule,
              octomap::KeyRay* ray)
{
  const Vec3 c = cell.box(tree.getResolution()).center();
  const octomap::point3d centre{ float(c[0]), float(c[1]), float(c[2]) };
  if (!tree.computeRayKeys(origin, centre, *ray))
    return true;  // outside the key range: no evidence of occlusion
  for (const octomap::OcTreeKey& key : *ray)
    if (voxelsOutside(cell, key) > kVisibilityNearVoxels && blocks(tree, key, rule))
      return false;
  return true;
}

/// visibleCells for either tree type (OcTree, CompactOcTree).
template <class Tree>
std::vector<Cell> visibleIn(std::vector<Cell> cells, const Tree& tree,
                            const std::vector<std::array<double, 3>>& viewpoints, const EvidenceRule& rule)
{
  std::vector<octomap::point3d> origins;
  octomap::OcTreeKey unused;
  for (const auto& v : viewpoints)
  {
    const octomap::point3d p{ float(v[0]), float(v[1]), float(v[2]) };
    if (tree.coordToKeyChecked(p, unused))
      origins.push_back(p);
  }
  if (origins.empty())
    return cells;
  octomap::KeyRay ray;
  std::vector<Cell> kept;
  for (Cell& cell : cells)
  {
    bool seen = false;
    for (std::size_t i = 0; i < origins.size() && !seen; ++i)
      seen = seenFrom(tree, origins[i], cell, rule, &ray);
    if (seen)
      kept.push_back(std::move(cell));
  }
  return kept;
}

}  // namespace

std::vector<Cell> visibleCells(std::vector<Cell> cells, const octomap::OcTree& tree,
                               const std::vector<std::array<double, 3>>& viewpoints, const EvidenceRule& rule)
{
  return visibleIn(std::move(cells), tree, viewpoints, rule);
}

std::vector<Cell> visibleCells(std::vector<Cell> cells, const CompactOcTree& tree,
                               const std::vector<std::array<double, 3>>& viewpoints, const EvidenceRule& rule)
{
  return visibleIn(std::move(cells), tree, viewpoints, rule);
}

}  // namespace spatial_change_detection
