#pragma once

// Tree::search(key) for a run of nearby keys (extent_growth.h asks for the 26 neighbours of each
// voxel it reaches): the descent restarts from the deepest node the previous key's path shares
// with this one, a level or two above the leaves for a neighbour, instead of from the root.

#include <algorithm>
#include <array>

#include <octomap/OcTreeKey.h>

namespace spatial_change_detection
{
/// For octomap::OcTree and CompactOcTree (16-level trees).
template <class Tree>
class SearchCursor
{
public:
  using Node = typename Tree::NodeType;

  explicit SearchCursor(const Tree& tree) : tree_(tree) { path_[0] = tree.getRoot(); }

  /// What tree.search(key) returns: the leaf (or finest node) holding the key; null in unknown space.
  const Node* search(const octomap::OcTreeKey& key)
  {
    if (!path_[0])
      return nullptr;
    const unsigned differ = (key[0] ^ last_[0]) | (key[1] ^ last_[1]) | (key[2] ^ last_[2]);
    // A node at depth d holds the keys that share their top d bits.
    const int shared = differ == 0 ? kDepth : __builtin_clz(differ) - 16;
    int depth = std::min(shared, valid_depth_);
    const Node* node = path_[depth];
    last_ = key;
    for (; depth < kDepth && tree_.nodeHasChildren(node); ++depth)
    {
      const unsigned pos = octomap::computeChildIdx(key, kDepth - 1 - depth);
      if (!tree_.nodeChildExists(node, pos))
      {
        valid_depth_ = depth;
        return nullptr;
      }
      node = tree_.getNodeChild(node, pos);
      path_[depth + 1] = node;
    }
    valid_depth_ = depth;
    return node;
  }

private:
  static constexpr int kDepth = 16;
  const Tree& tree_;
  std::array<const Node*, kDepth + 1> path_{};  ///< path_[d]: the node at depth d on last_'s path
  int valid_depth_ = 0;                          ///< path_[0..valid_depth_] hold for last_
  octomap::OcTreeKey last_{ 0, 0, 0 };
};
}  // namespace spatial_change_detection
