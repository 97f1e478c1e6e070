// `fast`: the ratio test by one walk over both trees together (each node of one tree with the
// node of the other on the same cube; subtrees unknown in the other are skipped); its clustering
// is connectedComponents() in clusters.cpp (union-find over cell ids).
// Comparison is O(N + M) node visits, clustering O(N * 26 * depths present). The tolerance ring
// (only for cells the ratio test flags) is one descent per cell over integer key ranges from the
// smallest node containing the grown cell: O(depth + (2k+1)^3) for a finest cell.
// The walks are templates over the tree type: liboctomap's OcTree, or the CompactOcTree that
// detect reads big maps into (compact_compare.h); both give the same cells.
#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include "scd_core/algorithm.h"

#include "clusters.h"
#include "compact_compare.h"
#include "region_compare.h"

namespace spatial_change_detection
{
namespace
{
/// The node type of a tree (octomap::OcTreeNode, CompactOcTreeNode): the walks below run on both.
template <class Tree>
using NodeOf = typename Tree::NodeType;

template <class Tree>
void countSubtree(const Tree& tree, const NodeOf<Tree>* node, const EvidenceRule& rule,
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

template <class Tree>
OverlapCount countUnder(const Tree& tree, const Cell& query, const EvidenceRule& rule)
{
  OverlapCount count;
  const NodeOf<Tree>* node = tree.getRoot();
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

/// countUnder, continued from `node`: the node of `tree` at depth `node_depth` that covers
/// `query` (or a coarser leaf covering it).
template <class Tree>
OverlapCount countBelow(const Tree& tree, const NodeOf<Tree>* node, int node_depth,
                        const Cell& query, const EvidenceRule& rule)
{
  OverlapCount count;
  const octomap::OcTreeKey key = query.minKey();
  for (int depth = node_depth; depth < query.depth; ++depth)
  {
    if (!tree.nodeHasChildren(node))
      break;
    const unsigned pos = octomap::computeChildIdx(key, kMaxDepth - 1 - depth);
    if (!tree.nodeChildExists(node, pos))
      return count;
    node = tree.getNodeChild(node, pos);
  }
  countSubtree(tree, node, rule, &count);
  return count;
}

/**
 * ratioContradicted as one walk over both trees: each node of `tree` goes with the node of
 * `other` on the same cube (or the coarser leaf of `other` covering it). Subtrees with no node in
 * `other` (unknown there: no evidence) are skipped, and no query descends from the root; the
 * counts are countUnder's, so the cells are the default composition's. Visits each node of
 * either tree at most once (plus the clip pieces' short descents).
 */
template <class Tree>
class JointWalk
{
public:
  /// region (optional): only leaves overlapping it are compared, whole (cut to clip alone).
  JointWalk(const Tree& tree, const Tree& other, const BoundingBox* clip,
            const EvidenceRule& rule, double ratio, const BoundingBox* region = nullptr)
    : tree_(tree), other_(other), clip_(clip), region_(region), rule_(rule), ratio_(ratio),
      resolution_(tree.getResolution())
  {
  }

  std::vector<Cell> run()
  {
    if (tree_.getRoot() && other_.getRoot())
    {
      Cell root;
      root.depth = 0;
      visit(tree_.getRoot(), other_.getRoot(), 0, root);
    }
    return take();
  }

  /// The cells found so far, sorted.
  std::vector<Cell> take()
  {
    std::sort(found_.begin(), found_.end());
    return std::move(found_);
  }

  bool inClip(const Cell& cell) const
  {
    return (!clip_ || cell.box(resolution_).overlaps(*clip_)) && (!region_ || cell.box(resolution_).overlaps(*region_));
  }

  /// The walk from `node` (on `cell`) down, with `peer` the node of `other` at depth `peer_depth`
  /// on or around the cube.
  void visit(const NodeOf<Tree>* node, const NodeOf<Tree>* peer, int peer_depth, const Cell& cell)
  {
    if (!inClip(cell))
      return;
    if (!tree_.nodeHasChildren(node))
    {
      leaf(node, peer, peer_depth, cell);
      return;
    }
    const bool peer_is_leaf = !other_.nodeHasChildren(peer);
    if (peer_is_leaf && !leafMayContradict(peer))
      return;  // every cell below counts just this leaf, so none is contradicted
    for (unsigned pos = 0; pos < 8; ++pos)
    {
      if (!tree_.nodeChildExists(node, pos))
        continue;
      if (peer_is_leaf)
      {
        visit(tree_.getNodeChild(node, pos), peer, peer_depth, cell.child(static_cast<int>(pos)));
      }
      else if (other_.nodeChildExists(peer, pos))
      {
        visit(tree_.getNodeChild(node, pos), other_.getNodeChild(peer, pos), cell.depth + 1,
              cell.child(static_cast<int>(pos)));
      }
      // else: unknown in `other`, so every count below is 0 and nothing there is contradicted
    }
  }

  /// The leaf `node` (on `cell`) against `peer`, the node of `other` at depth `peer_depth` on or
  /// around it: its occupied cells (cut to the clip box) that the ratio test flags are kept.
  void leaf(const NodeOf<Tree>* node, const NodeOf<Tree>* peer, int peer_depth, const Cell& cell)
  {
    Cell leaf = cell;
    leaf.occupied = tree_.isNodeOccupied(node);
    leaf.log_odds = node->getLogOdds();
    if (rule_.classify(leaf) != Evidence::Occupied)
      return;
    if (!clip_)
    {
      check(leaf, peer, peer_depth);
      return;
    }
    pieces_.clear();
    clipCell(leaf, *clip_, resolution_, &pieces_);
    for (const Cell& piece : pieces_)
      check(piece, peer, peer_depth);
  }

private:
  /// Whether a count of this one leaf of `other` ({1, 0}, {1, 1} or {0, 0}) can fail the ratio test.
  bool leafMayContradict(const NodeOf<Tree>* leaf) const
  {
    OverlapCount count;
    countSubtree(other_, leaf, rule_, &count);
    return contradicts(count, ratio_);
  }

  void check(const Cell& cell, const NodeOf<Tree>* peer, int peer_depth)
  {
    if (contradicts(countBelow(other_, peer, peer_depth, cell, rule_), ratio_))
      found_.push_back(cell);
  }

  const Tree& tree_;
  const Tree& other_;
  const BoundingBox* clip_;
  const BoundingBox* region_;
  const EvidenceRule rule_;
  const double ratio_;
  const double resolution_;
  std::vector<Cell> pieces_;  ///< scratch: one leaf cut to the clip box
  std::vector<Cell> found_;
};

/**
 * Both directions' JointWalks in one: while both trees have inner nodes on a cube, each pair is
 * visited once instead of once per direction; from the first leaf (or clip boundary) down, each
 * walk goes on alone exactly as it would have from there.
 */
template <class Tree>
void visitBoth(const Tree& target, const Tree& model, const NodeOf<Tree>* a,
               const NodeOf<Tree>* b, const Cell& cell, JointWalk<Tree>* exceeding, JointWalk<Tree>* missing)
{
  if (!exceeding->inClip(cell) || !missing->inClip(cell) || !target.nodeHasChildren(a) || !model.nodeHasChildren(b))
  {
    exceeding->visit(a, b, cell.depth, cell);
    missing->visit(b, a, cell.depth, cell);
    return;
  }
  // A child on one side only is unknown on the other: neither walk goes there.
  for (unsigned pos = 0; pos < 8; ++pos)
  {
    if (!target.nodeChildExists(a, pos) || !model.nodeChildExists(b, pos))
      continue;
    const NodeOf<Tree>* child_a = target.getNodeChild(a, pos);
    const NodeOf<Tree>* child_b = model.getNodeChild(b, pos);
    const Cell child = cell.child(static_cast<int>(pos));
    // Most pairs are two leaves (the maps mostly agree): both walks' leaf step here, without the
    // recursion's frame and checks.
    if (!target.nodeHasChildren(child_a) && !model.nodeHasChildren(child_b) && exceeding->inClip(child) &&
        missing->inClip(child))
    {
      exceeding->leaf(child_a, child_b, child.depth, child);
      missing->leaf(child_b, child_a, child.depth, child);
      continue;
    }
    visitBoth(target, model, child_a, child_b, child, exceeding, missing);
  }
}

/// A pair of inner nodes (target, model) on one cube, below which visitBoth runs on its own.
template <class Tree>
struct BothTask
{
  const NodeOf<Tree>* a;
  const NodeOf<Tree>* b;
  Cell cell;
};

/// The joint walk cut into at least `wanted` tasks where the trees allow it: pairs are expanded
/// level by level (the maps of a site sit in a few octants, so a fixed cut depth would leave one
/// task), down to depth 12 at most. What visitBoth would do on the way (a leaf, a clip boundary)
/// is done here, in these walks.
template <class Tree>
std::vector<BothTask<Tree>> splitBoth(const Tree& target, const Tree& model, const Cell& root,
                                std::size_t wanted, JointWalk<Tree>* exceeding, JointWalk<Tree>* missing)
{
  constexpr int kMaxSplitDepth = 12;
  std::vector<BothTask<Tree>> tasks{ { target.getRoot(), model.getRoot(), root } };
  bool expanded = true;
  while (expanded && tasks.size() < wanted)
  {
    expanded = false;
    std::vector<BothTask<Tree>> next;
    for (const BothTask<Tree>& task : tasks)
    {
      const NodeOf<Tree> *a = task.a, *b = task.b;
      const Cell& cell = task.cell;
      if (!exceeding->inClip(cell) || !missing->inClip(cell) || !target.nodeHasChildren(a) ||
          !model.nodeHasChildren(b))
      {
        exceeding->visit(a, b, cell.depth, cell);
        missing->visit(b, a, cell.depth, cell);
        continue;
      }
      if (cell.depth >= kMaxSplitDepth)
      {
        next.push_back(task);
        continue;
      }
      for (unsigned pos = 0; pos < 8; ++pos)
      {
        if (target.nodeChildExists(a, pos) && model.nodeChildExists(b, pos))
          next.push_back({ target.getNodeChild(a, pos), model.getNodeChild(b, pos), cell.child(static_cast<int>(pos)) });
      }
      expanded = true;
    }
    tasks.swap(next);
  }
  return tasks;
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
template <class Tree>
bool occupiedInRing(const Tree& tree, const NodeOf<Tree>* node, const Cell& cell,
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

template <class Tree>
bool occupiedInRing(const Tree& tree, const Cell& query, int ring_voxels)
{
  const NodeOf<Tree>* root = tree.getRoot();
  if (!root)
    return false;
  const KeyRange cell = rangeOf(query);
  KeyRange grown = cell;
  for (int i = 0; i < 3; ++i)
  {
    grown.lo[i] -= ring_voxels;
    grown.hi[i] += ring_voxels;
  }
  // Start at the smallest node containing all of `grown` (what lies outside it cannot
  // intersect): its ancestors have 8 children to test per level and contain the query, so they
  // never answer.
  Cell start;
  start.depth = 0;
  const NodeOf<Tree>* node = root;
  while (start.depth < kMaxDepth)
  {
    const int shift = kMaxDepth - 1 - start.depth;
    int pos = 0;
    bool common = true;
    for (int i = 0; i < 3 && common; ++i)
    {
      common = grown.lo[i] >= 0 && grown.hi[i] < (std::int64_t{ 1 } << kMaxDepth) &&
               (grown.lo[i] >> shift) == (grown.hi[i] >> shift);
      pos |= static_cast<int>((grown.lo[i] >> shift) & 1) << i;
    }
    if (!common)
      break;
    if (!tree.nodeHasChildren(node))
      return false;  // a leaf containing the query: overlaps it, so it is not in the ring
    if (!tree.nodeChildExists(node, static_cast<unsigned>(pos)))
      return false;  // unknown around the query
    node = tree.getNodeChild(node, static_cast<unsigned>(pos));
    start = start.child(pos);
  }
  return occupiedInRing(tree, node, start, grown, cell);
}

/// Every walk's cells in one sorted list: the same list one walk over the whole tree finds.
template <class Tree>
std::vector<Cell> gather(JointWalk<Tree>* first, std::vector<JointWalk<Tree>>* rest)
{
  std::vector<Cell> all = first->take();
  for (JointWalk<Tree>& walk : *rest)
  {
    std::vector<Cell> part = walk.take();
    all.insert(all.end(), part.begin(), part.end());
  }
  std::sort(all.begin(), all.end());
  return all;
}

/// ratioContradictedBoth on `num_threads` (>= 1) threads, for either tree type.
template <class Tree>
void walkBoth(const Tree& model, const Tree& target, const BoundingBox* clip, const EvidenceRule& rule,
              double exceeding_ratio, double missing_ratio, int num_threads, std::vector<Cell>* exceeding,
              std::vector<Cell>* missing)
{
  JointWalk exceeding_walk(target, model, clip, rule, exceeding_ratio);
  JointWalk missing_walk(model, target, clip, rule, missing_ratio);
  if (!(target.getRoot() && model.getRoot()))
    return;
  Cell root;
  root.depth = 0;
  if (num_threads == 1)
  {
    visitBoth(target, model, target.getRoot(), model.getRoot(), root, &exceeding_walk, &missing_walk);
    *exceeding = exceeding_walk.take();
    *missing = missing_walk.take();
    return;
  }
  // Several tasks per thread, so one big subtree (a rack row, a wall) does not leave the others idle.
  const std::vector<BothTask<Tree>> tasks =
      splitBoth(target, model, root, 16 * static_cast<std::size_t>(num_threads), &exceeding_walk, &missing_walk);
  std::vector<JointWalk<Tree>> exceeding_walks, missing_walks;
  exceeding_walks.reserve(num_threads);
  missing_walks.reserve(num_threads);
  for (int i = 0; i < num_threads; ++i)
  {
    exceeding_walks.emplace_back(target, model, clip, rule, exceeding_ratio);
    missing_walks.emplace_back(model, target, clip, rule, missing_ratio);
  }
  std::atomic<std::size_t> next{ 0 };
  auto work = [&](int t) {
    for (std::size_t i = next++; i < tasks.size(); i = next++)
      visitBoth(target, model, tasks[i].a, tasks[i].b, tasks[i].cell, &exceeding_walks[t], &missing_walks[t]);
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < num_threads; ++t)
    threads.emplace_back(work, t);
  work(0);
  for (std::thread& thread : threads)
    thread.join();
  *exceeding = gather(&exceeding_walk, &exceeding_walks);
  *missing = gather(&missing_walk, &missing_walks);
}

class FastAlgorithm : public DetectionAlgorithm
{
public:
  explicit FastAlgorithm(int num_threads) : num_threads_(std::max(1, num_threads)) {}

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

  std::vector<Cell> ratioContradicted(const octomap::OcTree& tree, const octomap::OcTree& other,
                                      const BoundingBox* clip, const EvidenceRule& rule, double ratio) const override
  {
    return JointWalk(tree, other, clip, rule, ratio).run();
  }

  void ratioContradictedBoth(const octomap::OcTree& model, const octomap::OcTree& target, const BoundingBox* clip,
                             const EvidenceRule& rule, double exceeding_ratio, double missing_ratio,
                             std::vector<Cell>* exceeding, std::vector<Cell>* missing) const override
  {
    walkBoth(model, target, clip, rule, exceeding_ratio, missing_ratio, num_threads_, exceeding, missing);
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
    return connectedComponents(cells);
  }

private:
  int num_threads_;
};
}  // namespace

std::vector<Cell> ratioContradictedNear(const octomap::OcTree& tree, const octomap::OcTree& other,
                                        const BoundingBox* clip, const BoundingBox& region, const EvidenceRule& rule,
                                        double ratio)
{
  return JointWalk(tree, other, clip, rule, ratio, &region).run();
}

void compactRatioContradictedBoth(const CompactOcTree& model, const CompactOcTree& target, const BoundingBox* clip,
                                  const EvidenceRule& rule, double exceeding_ratio, double missing_ratio,
                                  int num_threads, std::vector<Cell>* exceeding, std::vector<Cell>* missing)
{
  walkBoth(model, target, clip, rule, exceeding_ratio, missing_ratio, std::max(1, num_threads), exceeding, missing);
}

std::vector<bool> compactOccupiedNearby(const std::vector<Cell>& queries, const CompactOcTree& other, int ring_voxels)
{
  std::vector<bool> nearby(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i)
    nearby[i] = occupiedInRing(other, queries[i], ring_voxels);
  return nearby;
}

std::unique_ptr<DetectionAlgorithm> makeFastAlgorithm(int num_threads)
{
  return std::make_unique<FastAlgorithm>(num_threads);
}

std::unique_ptr<DetectionAlgorithm> makeAlgorithm(Algorithm algorithm, int num_threads)
{
  return algorithm == Algorithm::Thesis ? makeThesisAlgorithm() : makeFastAlgorithm(num_threads);
}

}  // namespace spatial_change_detection
