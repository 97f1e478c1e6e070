/**
 * @file batch_descent.h
 * @brief The one Morton-ordered descent behind applySortedUpdates, whole or split into subtrees
 *        that threads update side by side (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_BATCH_DESCENT_H
#define SCD_CORE_BUILDER_BATCH_DESCENT_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <octomap/OcTree.h>

#include "morton_update.h"

namespace spatial_change_detection
{
namespace builder
{
namespace descent_detail
{
constexpr unsigned kTreeDepth = 16;
}  // namespace descent_detail

/**
 * Applies sorted update codes below one node as sequential OcTree::updateNode calls would (see
 * applySortedUpdates). Nodes are created, expanded and pruned through `nodes`, which may be
 * another OcTree than the one they belong to: those calls touch only the node given and the
 * calling tree's node count, so a thread's own (empty) tree keeps that thread's count.
 */
class BatchDescent
{
public:
  BatchDescent(const octomap::OcTree& model, octomap::OcTree& nodes, std::vector<CellChange>* changes)
    : model_(model)
    , nodes_(nodes)
    , changes_(changes)
    , hit_(model.getProbHitLog())
    , miss_(model.getProbMissLog())
    , clamp_min_(model.getClampingThresMinLog())
    , clamp_max_(model.getClampingThresMaxLog())
    , occupied_(model.getOccupancyThresLog())
  {
  }

  /** @return true if the subtree changed (false: every update was a no-op at a clamping bound). */
  bool run(octomap::OcTreeNode* node, unsigned depth, bool created, const std::uint64_t* b, const std::uint64_t* e)
  {
    if (depth == descent_detail::kTreeDepth)
      return leaf(node, created, b, e);
    if (abortsEarly(node, created, b, e))
      return false;
    if ((created || !model_.nodeHasChildren(node)) && updatesAllAlike(depth, b, e))
      return leaf(node, created, b, e);
    if (depth + 1 == descent_detail::kTreeDepth)
      return leafParent(node, created, b, e);
    bool changed = false;
    forEachChild(node, depth, created, b, e, [](const std::uint64_t* p) { return *p; },
                 [&](octomap::OcTreeNode* child, bool child_created, const std::uint64_t* p, const std::uint64_t* q) {
                   changed |= run(child, depth + 1, child_created, p, q);
                 },
                 &changed);
    // Sequential updateNode calls that all abort early never re-evaluate the ancestors either.
    if (changed)
      reevaluate(node);
    return changed;
  }

  /** A pruned leaf that these updates cannot change (updateNode's early abort). */
  bool abortsEarly(const octomap::OcTreeNode* node, bool created, const std::uint64_t* b, const std::uint64_t* e) const
  {
    return !model_.nodeHasChildren(node) && !created && isSaturated(node->getLogOdds(), b, e);
  }

  /**
   * Calls visit(child, created, first, last) for each child of node (at depth) that items [b, e)
   * fall in, in order, after making sure it exists; sets *changed if one had to be made. Items
   * are codes or runs of codes each inside one child, code(item) the (first) code.
   */
  template <class Item, class Code, class Visit>
  void forEachChild(octomap::OcTreeNode* node, unsigned depth, bool created, const Item* b, const Item* e,
                    const Code& code, const Visit& visit, bool* changed)
  {
    const unsigned shift = 3 * (descent_detail::kTreeDepth - 1 - depth) + 1;
    for (const Item* p = b; p != e;)
    {
      const unsigned child = unsigned(code(p) >> shift) & 7u;
      const auto in_child = [&code, shift, child](const Item& c) { return (unsigned(code(&c) >> shift) & 7u) == child; };
      // Near the root a node holds most of the scan's codes: finding where a child's codes end by
      // bisection instead of a scan saves a pass over all codes per tree level.
      const Item* q = p + 1;
      if (e - p > 32)
        q = std::partition_point(q, e, in_child);
      else
        while (q != e && in_child(*q))
          ++q;
      bool child_created = false;
      octomap::OcTreeNode* next = ensureChild(node, child, created, &child_created, changed);
      visit(next, child_created, p, q);
      p = q;
    }
  }

  /**
   * The child of `node` (created: node was made in this scan), made if missing by
   * OccupancyOcTreeBase::updateNodeRecurs's rule: a childless old node is a pruned leaf and is
   * expanded; otherwise only the requested child is created (*child_created). Sets *changed if
   * it made anything.
   */
  octomap::OcTreeNode* ensureChild(octomap::OcTreeNode* node, unsigned child, bool created, bool* child_created,
                                   bool* changed)
  {
    if (!model_.nodeChildExists(node, child))
    {
      if (!model_.nodeHasChildren(node) && !created)
        nodes_.expandNode(node);
      else
      {
        nodes_.createNodeChild(node, child);
        *child_created = true;
      }
      *changed = true;
    }
    return model_.getNodeChild(node, child);
  }

  /**
   * What updateNode does to each ancestor on its way back up: prune (OcTree::pruneNode), or take
   * the children's maximum (updateOccupancyChildren). Both tests in one pass over the children,
   * with liboctomap's comparisons: collapsible = all eight exist, none has children, all values
   * equal to the first's; the maximum as getMaxChildLogOdds takes it. The library's calls made
   * two passes, through the library's virtual functions, for each of a scan's inner nodes.
   */
  void reevaluate(octomap::OcTreeNode* node)
  {
    float max = -std::numeric_limits<float>::max();
    bool collapsible = true;
    const octomap::OcTreeNode* first = nullptr;
    for (unsigned i = 0; i < 8; ++i)
    {
      if (!model_.nodeChildExists(node, i))
      {
        collapsible = false;
        continue;
      }
      const octomap::OcTreeNode* child = model_.getNodeChild(node, i);
      if (!first)
        first = child;
      collapsible = collapsible && !model_.nodeHasChildren(child) && child->getValue() == first->getValue();
      const float l = child->getLogOdds();
      if (l > max)
        max = l;
    }
    if (!(collapsible && nodes_.pruneNode(node)))
      node->setLogOdds(max);
  }

private:
  /**
   * Whether [b, e) updates every voxel below a node at depth, all hit or all miss. For a new node
   * or a pruned leaf the sequential calls would then make (or expand to) children that all end
   * at the same value and are pruned back into the node, which ends as one leaf updated once:
   * leaf() on it gives that tree without making and deleting the children (a scan's free space
   * fills whole blocks).
   */
  static bool updatesAllAlike(unsigned depth, const std::uint64_t* b, const std::uint64_t* e)
  {
    if (std::size_t(e - b) != std::size_t(1) << (3 * (descent_detail::kTreeDepth - depth)))
      return false;
    const std::uint64_t hit = *b & 1;
    for (const std::uint64_t* p = b + 1; p != e; ++p)
      if ((*p & 1) != hit)
        return false;
    return true;
  }

  /**
   * run() one level above the leaves, where each code is one child: the children in a loop, not
   * a call and a search for the end of each child's codes (most of a scan's nodes are here).
   */
  bool leafParent(octomap::OcTreeNode* node, bool created, const std::uint64_t* b, const std::uint64_t* e)
  {
    bool changed = false;
    for (const std::uint64_t* p = b; p != e; ++p)
    {
      const unsigned child = unsigned(*p >> 1) & 7u;
      bool child_created = false;
      octomap::OcTreeNode* next = ensureChild(node, child, created, &child_created, &changed);
      changed |= leaf(next, child_created, p, p + 1);
    }
    if (changed)
      reevaluate(node);
    return changed;
  }

  /** Updates a leaf (or, see updatesAllAlike, a node standing for all voxels of [b, e)) with *b's kind. */
  bool leaf(octomap::OcTreeNode* node, bool created, const std::uint64_t* b, const std::uint64_t* e)
  {
    const bool hit = (*b & 1) != 0;
    if (!created && isSaturated(node->getLogOdds(), b, e))
      return false;  // updateNode's early abort: a leaf at the bound in the update's direction
    const bool was_occupied = node->getLogOdds() >= occupied_;
    model_.updateNodeLogOdds(node, hit ? hit_ : miss_);
    if (changes_)
    {
      const bool is_occupied = node->getLogOdds() >= occupied_;
      if (created || was_occupied != is_occupied)
        for (const std::uint64_t* p = b; p != e; ++p)
          changes_->push_back({ keyOfCode(*p), is_occupied });
    }
    return true;
  }

  bool isSaturated(float log_odds, const std::uint64_t* b, const std::uint64_t* e) const
  {
    const bool at_max = log_odds >= clamp_max_, at_min = log_odds <= clamp_min_;
    if (!at_max && !at_min)
      return false;
    for (const std::uint64_t* p = b; p != e; ++p)
      if (((*p & 1) != 0) != at_max)
        return false;
    return true;
  }

  const octomap::OcTree& model_;  // the tree updated: its sensor model and clamping
  octomap::OcTree& nodes_;        // creates and deletes nodes, counting them
  std::vector<CellChange>* changes_;
  const float hit_, miss_, clamp_min_, clamp_max_, occupied_;
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_BATCH_DESCENT_H
