#include "scd_core/cell.h"

#include <algorithm>
#include <tuple>

namespace spatial_change_detection
{
namespace
{
// OctoMap's key of the cube whose min corner is the coordinate 0 (tree_max_val).
constexpr double kKeyOffset = 32768.0;

void visitNode(const octomap::OcTree& tree, const octomap::OcTreeNode* node, const Cell& cell,
               const BoundingBox* clip, const CellVisitor& visit)
{
  if (clip && !cell.box(tree.getResolution()).overlaps(*clip))
    return;
  if (!tree.nodeHasChildren(node))
  {
    Cell leaf = cell;
    leaf.occupied = tree.isNodeOccupied(node);
    leaf.log_odds = node->getLogOdds();
    visit(leaf);
    return;
  }
  for (int pos = 0; pos < 8; ++pos)
  {
    if (tree.nodeChildExists(node, pos))
      visitNode(tree, tree.getNodeChild(node, pos), cell.child(pos), clip, visit);
  }
}
}  // namespace

double Cell::size(double resolution) const
{
  return resolution * static_cast<double>(1u << (kMaxDepth - depth));
}

BoundingBox Cell::box(double resolution) const
{
  const double edge = size(resolution);
  const unsigned shift = kMaxDepth - depth;
  Vec3 center;
  for (int i = 0; i < 3; ++i)
    center[i] = (static_cast<double>(index[i] << shift) - kKeyOffset) * resolution + 0.5 * edge;
  return BoundingBox(center, { edge, edge, edge });
}

bool operator<(const Cell& a, const Cell& b)
{
  return std::make_tuple(a.depth, a.index[2], a.index[1], a.index[0]) <
         std::make_tuple(b.depth, b.index[2], b.index[1], b.index[0]);
}

bool operator==(const Cell& a, const Cell& b)
{
  return a.depth == b.depth && a.index == b.index && a.occupied == b.occupied;
}

void forEachLeaf(const octomap::OcTree& tree, const BoundingBox* clip, const CellVisitor& visit)
{
  const octomap::OcTreeNode* root = tree.getRoot();
  if (!root)
    return;
  Cell root_cell;
  root_cell.depth = 0;
  visitNode(tree, root, root_cell, clip, visit);
}

void clipCell(const Cell& cell, const BoundingBox& clip, double resolution, std::vector<Cell>* out)
{
  const BoundingBox box = cell.box(resolution);
  if (!box.overlaps(clip))
    return;
  if (clip.contains(box))
  {
    out->push_back(cell);
    return;
  }
  if (cell.depth == kMaxDepth)
  {
    if (clip.containsPoint(box.center()))
      out->push_back(cell);
    return;
  }
  for (int pos = 0; pos < 8; ++pos)
    clipCell(cell.child(pos), clip, resolution, out);
}

EvidenceRule EvidenceRule::fromProbabilities(double free_max_probability, double occupied_min_probability)
{
  EvidenceRule rule;
  rule.free_max_log_odds = octomap::logodds(free_max_probability);
  rule.occupied_min_log_odds = octomap::logodds(occupied_min_probability);
  return rule;
}

std::vector<Cell> occupiedCells(const octomap::OcTree& tree, const BoundingBox* clip, const EvidenceRule& rule)
{
  std::vector<Cell> cells;
  const double resolution = tree.getResolution();
  forEachLeaf(tree, clip, [&](const Cell& leaf) {
    if (rule.classify(leaf) != Evidence::Occupied)
      return;
    if (clip)
      clipCell(leaf, *clip, resolution, &cells);
    else
      cells.push_back(leaf);
  });
  std::sort(cells.begin(), cells.end());
  return cells;
}

}  // namespace spatial_change_detection
