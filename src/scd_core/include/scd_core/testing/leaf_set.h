// Test helper: a tree's leaves as a comparable set (key, depth, occupied).
#ifndef SCD_CORE_TESTING_LEAF_SET_H
#define SCD_CORE_TESTING_LEAF_SET_H

#include <set>
#include <tuple>

#include <octomap/OcTree.h>

namespace scd_test
{
using Leaf = std::tuple<unsigned, unsigned, unsigned, unsigned, bool>;

template <class TREE>
std::set<Leaf> leafSet(const TREE& tree)
{
  std::set<Leaf> leaves;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
  {
    const octomap::OcTreeKey key = it.getKey();
    leaves.emplace(key[0], key[1], key[2], it.getDepth(), tree.isNodeOccupied(*it));
  }
  return leaves;
}
}  // namespace scd_test

#endif
