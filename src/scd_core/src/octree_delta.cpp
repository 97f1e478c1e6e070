#include "scd_core/octree_delta.h"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <set>
#include <sstream>
#include <utility>

namespace spatial_change_detection
{
namespace
{
using octomap::OcTree;
using octomap::OcTreeKey;
using octomap::OcTreeNode;

// octomap has no public way to give an empty tree a root.
struct TreeAccess : OcTree
{
  static OcTreeNode*& rootOf(OcTree& t) { return t.*(&TreeAccess::root); }
  static std::size_t& sizeOf(OcTree& t) { return t.*(&TreeAccess::tree_size); }
  static bool& sizeChangedOf(OcTree& t) { return t.*(&TreeAccess::size_changed); }
};
using AbstractChildren = octomap::AbstractOcTreeNode**;
// deleteNodeChild() frees a node but not its child array (it asserts there is none).
struct NodeAccess : OcTreeNode
{
  static AbstractChildren& childrenOf(OcTreeNode* n) { return n->*(&NodeAccess::children); }
};

std::uint64_t pack(unsigned x, unsigned y, unsigned z)
{
  return (static_cast<std::uint64_t>(x) << 32) | (static_cast<std::uint64_t>(y) << 16) | z;
}

OcTreeKey keyAtDepth(const OcTreeKey& key, unsigned depth, unsigned tree_depth)
{
  const unsigned mask = ~((1u << (tree_depth - depth)) - 1u) & 0xFFFFu;
  return OcTreeKey(key[0] & mask, key[1] & mask, key[2] & mask);
}

void serialise(const OcTree& tree, const OcTreeNode* node, OctreeDelta* delta, std::uint32_t* count)
{
  std::uint8_t mask = 0;
  for (unsigned c = 0; c < 8; ++c)
    if (tree.nodeChildExists(node, c))
      mask |= static_cast<std::uint8_t>(1u << c);
  delta->log_odds.push_back(node->getLogOdds());
  delta->child_masks.push_back(mask);
  ++*count;
  for (unsigned c = 0; c < 8; ++c)
    if (mask & (1u << c))
      serialise(tree, tree.getNodeChild(node, c), delta, count);
}

/// The node holding the cell `key` at depth <= cell_depth (a pruned leaf stops the walk); null if
/// the cell is unknown. *depth: the node's depth.
const OcTreeNode* coveringNode(const OcTree& tree, const OcTreeKey& key, unsigned cell_depth, unsigned* depth)
{
  const OcTreeNode* node = tree.getRoot();
  *depth = 0;
  while (node && *depth < cell_depth && tree.nodeHasChildren(node))
  {
    const unsigned idx = octomap::computeChildIdx(key, tree.getTreeDepth() - 1 - *depth);
    node = tree.nodeChildExists(node, idx) ? tree.getNodeChild(node, idx) : nullptr;
    ++*depth;
  }
  return node;
}

std::vector<std::uint64_t> cellsMeeting(const std::vector<builder::KeyBounds>& boxes, unsigned shift)
{
  std::vector<std::uint64_t> cells;
  for (const builder::KeyBounds& b : boxes)
    for (unsigned x = b.lo[0] >> shift; x <= (b.hi[0] >> shift); ++x)
      for (unsigned y = b.lo[1] >> shift; y <= (b.hi[1] >> shift); ++y)
        for (unsigned z = b.lo[2] >> shift; z <= (b.hi[2] >> shift); ++z)
          cells.push_back(pack(x, y, z));
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

/// Checks the pre-order subtree at *offset of a node at `depth`; advances *offset past it.
bool subtreeFits(const OctreeDelta& d, std::size_t* offset, unsigned depth, unsigned tree_depth, std::size_t end)
{
  if (*offset >= end || !std::isfinite(d.log_odds[*offset]))
    return false;
  const std::uint8_t mask = d.child_masks[(*offset)++];
  if (mask != 0 && depth >= tree_depth)
    return false;
  for (unsigned c = 0; c < 8; ++c)
    if ((mask & (1u << c)) && !subtreeFits(d, offset, depth + 1, tree_depth, end))
      return false;
  return true;
}

std::string validate(const OctreeDelta& d, const OcTree& tree)
{
  const unsigned tree_depth = tree.getTreeDepth();
  if (d.cell_depth + kDeltaCellLevels != tree_depth)
    return "cell depth " + std::to_string(d.cell_depth) + ", the tree's cells are at " +
           std::to_string(tree_depth - kDeltaCellLevels);
  if (d.depths.size() != d.keys.size() || d.node_counts.size() != d.keys.size() ||
      d.child_masks.size() != d.log_odds.size())
    return "arrays of unequal lengths";
  std::size_t offset = 0;
  for (std::size_t i = 0; i < d.keys.size(); ++i)
  {
    if (d.depths[i] > d.cell_depth || (d.node_counts[i] == 0 && d.depths[i] != d.cell_depth))
      return "entry " + std::to_string(i) + ": depth " + std::to_string(d.depths[i]) + " for " +
             std::to_string(d.node_counts[i]) + " nodes";
    const std::size_t end = offset + d.node_counts[i];
    if (end > d.log_odds.size() || (d.node_counts[i] > 0 && (!subtreeFits(d, &offset, d.depths[i], tree_depth, end) ||
                                                             offset != end)))
      return "entry " + std::to_string(i) + ": its " + std::to_string(d.node_counts[i]) +
             " nodes do not match their child masks";
  }
  if (offset != d.log_odds.size())
    return std::to_string(d.log_odds.size() - offset) + " nodes beyond the entries";
  return "";
}

void deleteChild(OcTree* tree, OcTreeNode* node, unsigned c);

/// Deletes the node's children; a leaf then, as octomap's pruning leaves one (no child array).
void clearChildren(OcTree* tree, OcTreeNode* node)
{
  for (unsigned c = 0; c < 8; ++c)
    if (tree->nodeChildExists(node, c))
      deleteChild(tree, node, c);
  AbstractChildren& children = NodeAccess::childrenOf(node);
  delete[] children;
  children = nullptr;
}

void deleteChild(OcTree* tree, OcTreeNode* node, unsigned c)
{
  clearChildren(tree, tree->getNodeChild(node, c));
  tree->deleteNodeChild(node, c);  // deletes that node only
}

/**
 * The path from the root to the node of `key` at `depth`, made where missing (pruned leaves on
 * the way expanded, as octomap does when it updates below one); empty if `create` is false and
 * the node does not exist.
 */
std::vector<OcTreeNode*> pathTo(OcTree* tree, const OcTreeKey& key, unsigned depth, bool create)
{
  OcTreeNode*& root = TreeAccess::rootOf(*tree);
  bool fresh = false;  // a node made here has no children yet, but is no leaf to expand
  if (!root)
  {
    if (!create)
      return {};
    root = new OcTreeNode();
    ++TreeAccess::sizeOf(*tree);
    fresh = true;
  }
  std::vector<OcTreeNode*> path{ root };
  for (unsigned level = 0; level < depth; ++level)
  {
    OcTreeNode* node = path.back();
    const unsigned idx = octomap::computeChildIdx(key, tree->getTreeDepth() - 1 - level);
    if (!tree->nodeChildExists(node, idx))
    {
      if (!fresh && !tree->nodeHasChildren(node))
        tree->expandNode(node);
      else if (create)
      {
        tree->createNodeChild(node, idx);
        fresh = true;
      }
      else
        return {};
    }
    path.push_back(tree->getNodeChild(node, idx));
  }
  return path;
}

/// Makes node's subtree the pre-order one at *offset, reusing the nodes it has where the structure
/// is the same: between two views most of a cell's nodes stay, only their values change.
void update(OcTree* tree, OcTreeNode* node, const OctreeDelta& d, std::size_t* offset)
{
  node->setLogOdds(d.log_odds[*offset]);
  const std::uint8_t mask = d.child_masks[(*offset)++];
  for (unsigned c = 0; c < 8; ++c)
  {
    const bool have = tree->nodeChildExists(node, c);
    if (mask & (1u << c))
      update(tree, have ? tree->getNodeChild(node, c) : tree->createNodeChild(node, c), d, offset);
    else if (have)
      deleteChild(tree, node, c);
  }
  if (mask == 0)
    clearChildren(tree, node);  // a leaf now: no child array, as octomap's pruning leaves one
}

/// Inner nodes above the changed one: childless ones go (octomap's deleteNode does the same),
/// the others take the maximum of their children.
void updateAncestors(OcTree* tree, const OcTreeKey& key, std::vector<OcTreeNode*>* path)
{
  for (std::size_t i = path->size() - 1; i-- > 0;)
  {
    OcTreeNode* node = (*path)[i];
    if (tree->nodeHasChildren(node))
    {
      node->updateOccupancyChildren();
      continue;
    }
    if (i == 0)
      tree->clear();  // the last node went: empty, as a tree that never had one
    else
      deleteChild(tree, (*path)[i - 1], octomap::computeChildIdx(key, tree->getTreeDepth() - i));
  }
}

void applyEntry(OcTree* tree, const OctreeDelta& d, std::size_t i, std::size_t* offset)
{
  const unsigned depth = d.depths[i];
  const bool known = d.node_counts[i] > 0;
  std::vector<OcTreeNode*> path = pathTo(tree, d.keys[i], depth, known);
  if (path.empty())
    return;  // unknown in both
  OcTreeNode* node = path.back();
  if (known)
  {
    update(tree, node, d, offset);
    path.pop_back();  // it holds its own value
    for (std::size_t k = path.size(); k-- > 0;)
      path[k]->updateOccupancyChildren();
    return;
  }
  // validate(): an unknown entry is a cell, never the root
  clearChildren(tree, node);
  deleteChild(tree, path[path.size() - 2], octomap::computeChildIdx(d.keys[i], tree->getTreeDepth() - depth));
  path.pop_back();
  path.push_back(nullptr);  // updateAncestors starts above it
  updateAncestors(tree, d.keys[i], &path);
}
/// The key of a delta cell's first leaf (cellsMeeting packs cells as x << 32 | y << 16 | z, in
/// cell units).
OcTreeKey firstLeafOf(std::uint64_t cell)
{
  return OcTreeKey(static_cast<std::uint16_t>((cell >> 32) << kDeltaCellLevels),
                   static_cast<std::uint16_t>(((cell >> 16) & 0xFFFFu) << kDeltaCellLevels),
                   static_cast<std::uint16_t>((cell & 0xFFFFu) << kDeltaCellLevels));
}
}  // namespace

OctreeDelta extractDelta(const OcTree& tree, const std::vector<builder::KeyBounds>& boxes)
{
  OctreeDelta delta;
  const unsigned tree_depth = tree.getTreeDepth();
  delta.cell_depth = tree_depth - kDeltaCellLevels;
  std::set<std::pair<unsigned, std::uint64_t>> pruned_sent;  // a pruned leaf holds many cells
  for (const std::uint64_t cell : cellsMeeting(boxes, kDeltaCellLevels))
  {
    const OcTreeKey key = firstLeafOf(cell);
    unsigned depth = 0;
    const OcTreeNode* node = coveringNode(tree, key, delta.cell_depth, &depth);
    const OcTreeKey at = keyAtDepth(key, node ? depth : delta.cell_depth, tree_depth);
    if (node && depth < delta.cell_depth && !pruned_sent.insert({ depth, pack(at[0], at[1], at[2]) }).second)
      continue;
    std::uint32_t count = 0;
    if (node)
      serialise(tree, node, &delta, &count);
    delta.keys.push_back(at);
    delta.depths.push_back(static_cast<std::uint8_t>(node ? depth : delta.cell_depth));
    delta.node_counts.push_back(count);
  }
  return delta;
}

OctreeDelta DeltaEncoder::extract(const OcTree& tree, const std::vector<builder::KeyBounds>& boxes)
{
  OctreeDelta delta;
  const unsigned tree_depth = tree.getTreeDepth();
  delta.cell_depth = tree_depth - kDeltaCellLevels;
  std::set<std::pair<unsigned, std::uint64_t>> pruned_sent;
  OctreeDelta scratch;
  for (const std::uint64_t cell : cellsMeeting(boxes, kDeltaCellLevels))
  {
    const OcTreeKey key = firstLeafOf(cell);
    unsigned depth = 0;
    const OcTreeNode* node = coveringNode(tree, key, delta.cell_depth, &depth);
    // Unknown now is unknown since the last full map: only a reset or a box clear (both full)
    // make known space unknown. So the receivers have nothing there either.
    if (!node)
      continue;
    scratch.log_odds.clear();
    scratch.child_masks.clear();
    std::uint32_t count = 0;
    if (depth < delta.cell_depth)  // a pruned leaf: its depth and value say it all
    {
      scratch.log_odds.push_back(node->getLogOdds());
      scratch.child_masks.push_back(0);
      count = 1;
    }
    else
      serialise(tree, node, &scratch, &count);
    Cell& sent = sent_[cell];
    if (!sent.log_odds.empty() && sent.depth == depth && sent.log_odds == scratch.log_odds &&
        sent.child_masks == scratch.child_masks)
      continue;
    sent.depth = static_cast<std::uint8_t>(depth);
    sent.log_odds = scratch.log_odds;
    sent.child_masks = scratch.child_masks;
    const OcTreeKey at = keyAtDepth(key, depth, tree_depth);
    if (depth < delta.cell_depth && !pruned_sent.insert({ depth, pack(at[0], at[1], at[2]) }).second)
      continue;
    delta.keys.push_back(at);
    delta.depths.push_back(static_cast<std::uint8_t>(depth));
    delta.node_counts.push_back(count);
    delta.log_odds.insert(delta.log_odds.end(), scratch.log_odds.begin(), scratch.log_odds.end());
    delta.child_masks.insert(delta.child_masks.end(), scratch.child_masks.begin(), scratch.child_masks.end());
  }
  return delta;
}

bool applyDelta(const OctreeDelta& delta, OcTree* tree, std::string* error)
{
  const std::string problem = validate(delta, *tree);
  if (!problem.empty())
  {
    *error = "octree delta refused: " + problem;
    return false;
  }
  std::size_t offset = 0;
  for (std::size_t i = 0; i < delta.keys.size(); ++i)
    applyEntry(tree, delta, i, &offset);
  TreeAccess::sizeChangedOf(*tree) = true;
  return true;
}

bool sameOcTree(const OcTree& a, const OcTree& b, std::string* difference)
{
  std::ostringstream out;
  if (a.getResolution() != b.getResolution() || a.getTreeDepth() != b.getTreeDepth())
    out << "resolution or depth differ";
  auto ia = a.begin_tree(), ib = b.begin_tree();
  const auto ea = a.end_tree(), eb = b.end_tree();
  std::size_t n = 0;
  for (; out.tellp() == 0 && ia != ea && ib != eb; ++ia, ++ib, ++n)
  {
    if (ia.getKey() != ib.getKey() || ia.getDepth() != ib.getDepth() || ia.isLeaf() != ib.isLeaf() ||
             ia->getLogOdds() != ib->getLogOdds())
      out << "node " << n << " at key (" << ia.getKey()[0] << ", " << ia.getKey()[1] << ", " << ia.getKey()[2]
          << ") depth " << ia.getDepth() << " log-odds " << ia->getLogOdds() << (ia.isLeaf() ? " leaf" : " inner")
          << " vs key (" << ib.getKey()[0] << ", " << ib.getKey()[1] << ", " << ib.getKey()[2] << ") depth "
          << ib.getDepth() << " log-odds " << ib->getLogOdds() << (ib.isLeaf() ? " leaf" : " inner");
  }
  if (out.tellp() == 0 && (ia != ea || ib != eb))
    out << "node " << n << ": " << (ia == ea ? "the first" : "the second") << " tree ends";
  *difference = out.str();
  return difference->empty();
}

}  // namespace spatial_change_detection
