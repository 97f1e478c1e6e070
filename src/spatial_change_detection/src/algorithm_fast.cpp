// `fast`: overlap counts by one root-to-cell descent per query (plus the subtree under it), and
// clustering by union-find over cell ids with hash lookups of the 26 neighbour positions.
// Query cells of one tree are disjoint, so each node of the other tree is visited by at most one
// query: comparison is O(N * depth + M), clustering O(N * 26 * depths present). The tolerance
// ring (only for cells the ratio test flags) is one descent per cell over integer key ranges:
// O(depth + (2k+1)^3) for a finest cell.
#include <numeric>
#include <unordered_map>

#include "spatial_change_detection/algorithm.h"

namespace spatial_change_detection
{
namespace
{
void countSubtree(const octomap::OcTree& tree, const octomap::OcTreeNode* node, const EvidenceRule& rule,
                  OverlapCount* count)
{
  if (!tree.nodeHasChildren(node))
  {
    const Evidence evidence = rule.classify(tree.isNodeOccupied(node), node->getLogOdds());
    count->known += evidence != Evidence::None ? 1 : 0;
    count->occupied += evidence == Evidence::Occupied ? 1 : 0;
    return;
  }
  for (unsigned pos = 0; pos < 8; ++pos)
  {
    if (tree.nodeChildExists(node, pos))
      countSubtree(tree, tree.getNodeChild(node, pos), rule, count);
  }
}

OverlapCount countUnder(const octomap::OcTree& tree, const Cell& query, const EvidenceRule& rule)
{
  OverlapCount count;
  const octomap::OcTreeNode* node = tree.getRoot();
  if (!node)
    return count;
  const octomap::OcTreeKey key = query.minKey();
  for (int depth = 0; depth < query.depth; ++depth)
  {
    if (!tree.nodeHasChildren(node))
      break;  // a coarser leaf covers the whole query cell
    const unsigned pos = octomap::computeChildIdx(key, kMaxDepth - 1 - depth);
    if (!tree.nodeChildExists(node, pos))
      return count;  // unknown space
    node = tree.getNodeChild(node, pos);
  }
  countSubtree(tree, node, rule, &count);
  return count;
}

/// Inclusive ranges of finest-voxel keys per axis.
struct KeyRange
{
  std::array<std::int64_t, 3> lo, hi;
};

KeyRange rangeOf(const Cell& cell)
{
  KeyRange range;
  const int shift = kMaxDepth - cell.depth;
  for (int i = 0; i < 3; ++i)
  {
    range.lo[i] = static_cast<std::int64_t>(cell.index[i]) << shift;
    range.hi[i] = range.lo[i] + (std::int64_t{ 1 } << shift) - 1;
  }
  return range;
}

bool intersects(const KeyRange& a, const KeyRange& b)
{
  for (int i = 0; i < 3; ++i)
    if (a.hi[i] < b.lo[i] || b.hi[i] < a.lo[i])
      return false;
  return true;
}

bool inside(const KeyRange& inner, const KeyRange& outer)
{
  for (int i = 0; i < 3; ++i)
    if (inner.lo[i] < outer.lo[i] || inner.hi[i] > outer.hi[i])
      return false;
  return true;
}

/**
 * True if a leaf under `node` (the cube `cell`) that the tree classifies occupied intersects
 * `grown` but not `query`. Descends only into nodes that intersect `grown` and are not inside
 * `query` (their leaves all overlap the query), so it visits O(depth + ring voxels) nodes.
 */
bool occupiedInRing(const octomap::OcTree& tree, const octomap::OcTreeNode* node, const Cell& cell,
                    const KeyRange& grown, const KeyRange& query)
{
  const KeyRange range = rangeOf(cell);
  if (!intersects(range, grown) || inside(range, query))
    return false;
  if (!tree.nodeHasChildren(node))
    return !intersects(range, query) && tree.isNodeOccupied(node);
  for (unsigned pos = 0; pos < 8; ++pos)
  {
    if (tree.nodeChildExists(node, pos) &&
        occupiedInRing(tree, tree.getNodeChild(node, pos), cell.child(static_cast<int>(pos)), grown, query))
      return true;
  }
  return false;
}

bool occupiedInRing(const octomap::OcTree& tree, const Cell& query, int ring_voxels)
{
  const octomap::OcTreeNode* root = tree.getRoot();
  if (!root)
    return false;
  const KeyRange cell = rangeOf(query);
  KeyRange grown = cell;
  for (int i = 0; i < 3; ++i)
  {
    grown.lo[i] -= ring_voxels;
    grown.hi[i] += ring_voxels;
  }
  Cell root_cell;
  root_cell.depth = 0;
  return occupiedInRing(tree, root, root_cell, grown, cell);
}

class UnionFind
{
public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t i)
  {
    while (parent_[i] != i)
      i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent_[std::max(a, b)] = std::min(a, b);
  }

private:
  std::vector<std::size_t> parent_;
};

/// Cell id of the cube at `depth` that contains the same-depth-as-`cell` cube at `index`.
std::uint64_t ancestorId(const std::array<std::uint32_t, 3>& index, int from_depth, int depth)
{
  Cell ancestor;
  ancestor.depth = depth;
  for (int i = 0; i < 3; ++i)
    ancestor.index[i] = index[i] >> (from_depth - depth);
  return ancestor.id();
}

/// Unites cell i with every cell of equal or coarser size touching it; the finer side of each
/// neighbour pair always finds the coarser one, so all pairs are seen.
void uniteNeighbours(const std::vector<Cell>& cells, std::size_t i, const std::unordered_map<std::uint64_t, std::size_t>& ids,
                     const std::vector<int>& depths, UnionFind* sets)
{
  const Cell& cell = cells[i];
  const std::int64_t limit = std::int64_t{ 1 } << cell.depth;
  for (int offset = 0; offset < 27; ++offset)
  {
    if (offset == 13)
      continue;  // (0, 0, 0): the cell itself
    std::array<std::uint32_t, 3> index;
    bool inside = true;
    for (int axis = 0, rest = offset; axis < 3; ++axis, rest /= 3)
    {
      const std::int64_t value = static_cast<std::int64_t>(cell.index[axis]) + rest % 3 - 1;
      inside = inside && value >= 0 && value < limit;
      index[axis] = static_cast<std::uint32_t>(value);
    }
    if (!inside)
      continue;
    for (int depth : depths)
    {
      if (depth > cell.depth)
        continue;  // finer cells find this one themselves
      const auto found = ids.find(ancestorId(index, cell.depth, depth));
      if (found != ids.end())
      {
        sets->unite(i, found->second);
        break;  // disjoint cells: only one can contain this position
      }
    }
  }
}

class FastAlgorithm : public DetectionAlgorithm
{
public:
  Algorithm kind() const override { return Algorithm::Fast; }

  std::vector<OverlapCount> countOverlaps(const std::vector<Cell>& queries, const octomap::OcTree& other,
                                          const EvidenceRule& rule) const override
  {
    std::vector<OverlapCount> counts;
    counts.reserve(queries.size());
    for (const Cell& query : queries)
      counts.push_back(countUnder(other, query, rule));
    return counts;
  }

  std::vector<bool> occupiedNearby(const std::vector<Cell>& queries, const octomap::OcTree& other,
                                   int ring_voxels) const override
  {
    std::vector<bool> nearby(queries.size());
    for (std::size_t i = 0; i < queries.size(); ++i)
      nearby[i] = occupiedInRing(other, queries[i], ring_voxels);
    return nearby;
  }

  std::vector<OverlapCount> countInBoxes(const std::vector<BoundingBox>& boxes, const octomap::OcTree& tree,
                                         const EvidenceRule& rule) const override
  {
    std::vector<OverlapCount> counts(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i)
    {
      forEachLeaf(tree, &boxes[i], [&](const Cell& leaf) {
        const Evidence evidence = rule.classify(leaf);
        counts[i].known += evidence != Evidence::None ? 1 : 0;
        counts[i].occupied += evidence == Evidence::Occupied ? 1 : 0;
      });
    }
    return counts;
  }

  std::vector<std::vector<std::size_t>> cluster(const std::vector<Cell>& cells, double /*resolution*/) const override
  {
    std::unordered_map<std::uint64_t, std::size_t> ids;
    ids.reserve(cells.size() * 2);
    std::vector<bool> has_depth(kMaxDepth + 1, false);
    for (std::size_t i = 0; i < cells.size(); ++i)
    {
      ids.emplace(cells[i].id(), i);
      has_depth[cells[i].depth] = true;
    }
    std::vector<int> depths;  // finest first: most cells sit there
    for (int depth = kMaxDepth; depth >= 0; --depth)
      if (has_depth[depth])
        depths.push_back(depth);
    UnionFind sets(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i)
      uniteNeighbours(cells, i, ids, depths, &sets);
    return groups(cells.size(), &sets);
  }

private:
  static std::vector<std::vector<std::size_t>> groups(std::size_t n, UnionFind* sets)
  {
    std::unordered_map<std::size_t, std::size_t> slot;
    std::vector<std::vector<std::size_t>> out;
    for (std::size_t i = 0; i < n; ++i)
    {
      const auto inserted = slot.emplace(sets->find(i), out.size());
      if (inserted.second)
        out.emplace_back();
      out[inserted.first->second].push_back(i);
    }
    return out;
  }
};
}  // namespace

std::unique_ptr<DetectionAlgorithm> makeFastAlgorithm()
{
  return std::make_unique<FastAlgorithm>();
}

std::unique_ptr<DetectionAlgorithm> makeAlgorithm(Algorithm algorithm)
{
  return algorithm == Algorithm::Thesis ? makeThesisAlgorithm() : makeFastAlgorithm();
}

}  // namespace spatial_change_detection
