// The lookups extent growth runs on (search_cursor.h, leaf_key_set.h) answer as the plain ones:
// the cursor as Tree::search, both key sets as std::set.
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/compact_octree.h"
#include "../src/leaf_key_set.h"
#include "../src/search_cursor.h"

namespace scd = spatial_change_detection;

namespace
{
/// A pruned tree with occupied blobs, free space and unknown holes, as the maps have them.
octomap::OcTree blobTree()
{
  octomap::OcTree tree(0.05);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> at(-1.0, 1.0);
  for (int i = 0; i < 3000; ++i)
    tree.updateNode(octomap::point3d(at(rng), at(rng), at(rng) * 0.3), i % 3 != 0);
  for (double x = -0.5; x < 0.5; x += 0.05)  // a solid block: pruned leaves above the finest depth
    for (double y = -0.5; y < 0.5; y += 0.05)
      for (double z = 0.6; z < 0.9; z += 0.05)
        tree.updateNode(octomap::point3d(x, y, z), true);
  tree.prune();
  return tree;
}

/// A random walk of keys with 26-neighbour steps and a jump now and then.
std::vector<octomap::OcTreeKey> walk(const octomap::OcTree& tree, int n)
{
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> step(-1, 1), jump(0, 50);
  octomap::OcTreeKey key = tree.coordToKey(0.0, 0.0, 0.0);
  std::vector<octomap::OcTreeKey> keys;
  for (int i = 0; i < n; ++i)
  {
    if (jump(rng) == 0)
      key = tree.coordToKey(0.02 * step(rng) * jump(rng), 0.03 * jump(rng) - 0.7, 0.01 * jump(rng));
    for (int a = 0; a < 3; ++a)
      key[a] = static_cast<octomap::key_type>(key[a] + step(rng));
    keys.push_back(key);
  }
  return keys;
}

TEST(GrowthLookups, CursorFindsWhatSearchFindsOnLibOctomapTrees)
{
  const octomap::OcTree tree = blobTree();
  scd::SearchCursor<octomap::OcTree> cursor(tree);
  int known = 0;
  for (const octomap::OcTreeKey& key : walk(tree, 20000))
  {
    const octomap::OcTreeNode* expected = tree.search(key);
    ASSERT_EQ(cursor.search(key), expected) << key[0] << " " << key[1] << " " << key[2];
    known += expected ? 1 : 0;
  }
  EXPECT_GT(known, 1000);  // the walk went through known space, not only unknown
}

TEST(GrowthLookups, CursorFindsWhatSearchFindsOnCompactTrees)
{
  const octomap::OcTree source = blobTree();
  const scd::CompactOcTree tree(source);
  scd::SearchCursor<scd::CompactOcTree> cursor(tree);
  for (const octomap::OcTreeKey& key : walk(source, 20000))
    ASSERT_EQ(cursor.search(key), tree.search(key)) << key[0] << " " << key[1] << " " << key[2];
}

TEST(GrowthLookups, CursorOnAnEmptyTreeFindsNothing)
{
  const octomap::OcTree tree(0.1);
  scd::SearchCursor<octomap::OcTree> cursor(tree);
  EXPECT_EQ(cursor.search(octomap::OcTreeKey(32768, 32768, 32768)), nullptr);
}

TEST(GrowthLookups, KeySetsInsertAsStdSet)
{
  const std::array<int, 3> lo{ { 32700, 32750, 32760 } }, hi{ { 32800, 32790, 32775 } };
  scd::LeafKeyGrid grid(lo, hi);
  scd::LeafKeySet hashed;
  std::set<std::tuple<int, int, int>> expected;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> x(lo[0], hi[0]), y(lo[1], hi[1]), z(lo[2], hi[2]);
  for (int i = 0; i < 50000; ++i)  // more than the hash set's first capacity: it grows
  {
    const octomap::OcTreeKey key(x(rng), y(rng), z(rng));
    const bool fresh = expected.insert({ key[0], key[1], key[2] }).second;
    ASSERT_EQ(grid.insert(key), fresh);
    ASSERT_EQ(hashed.insert(key), fresh);
  }
  EXPECT_EQ(hashed.size(), expected.size());
  EXPECT_FALSE(grid.insert(octomap::OcTreeKey(hi[0] + 1, lo[1], lo[2])));  // outside the box: never walked into
  EXPECT_FALSE(scd::LeafKeyGrid::fits({ { 0, 0, 0 } }, { { 4095, 4095, 4095 } }));
}
}  // namespace
