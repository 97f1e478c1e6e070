// clearBox (~clear_bbx): the box becomes unknown, everything outside is kept value for value.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "scd_core/builder/box_clear.h"

using spatial_change_detection::builder::clearBox;

namespace
{
/** A 1.6 m cube of free voxels (pruned into large leaves) with an occupied slab at x = 0.5 m. */
octomap::OcTree blockTree()
{
  octomap::OcTree tree(0.05);
  for (double x = -0.775; x < 0.8; x += 0.05)
    for (double y = -0.775; y < 0.8; y += 0.05)
      for (double z = -0.775; z < 0.8; z += 0.05)
        tree.updateNode(x, y, z, std::fabs(x - 0.525) < 0.01);
  tree.prune();
  return tree;
}

bool insideKeys(const octomap::OcTree& t, const octomap::OcTreeKey& k, const octomap::point3d& lo,
                const octomap::point3d& hi)
{
  const octomap::OcTreeKey a = t.coordToKey(lo), b = t.coordToKey(hi);
  for (unsigned i = 0; i < 3; ++i)
    if (k[i] < a[i] || k[i] > b[i])
      return false;
  return true;
}
}  // namespace

TEST(BoxClear, VoxelsInsideBecomeUnknownAndEveryOtherVoxelKeepsItsValue)
{
  octomap::OcTree tree = blockTree();
  octomap::OcTree before(tree);
  before.expand();
  ASSERT_LT(tree.size(), before.size()) << "the test needs pruned leaves crossing the box face";
  // Off the pruned leaves' grid on purpose, and through the occupied slab.
  const octomap::point3d lo(0.12f, -0.33f, -0.21f), hi(0.61f, 0.07f, 0.18f);
  std::size_t inside = 0;
  for (auto it = before.begin_leafs(); it != before.end_leafs(); ++it)
    inside += insideKeys(before, it.getKey(), lo, hi);

  EXPECT_EQ(clearBox(tree, lo, hi), inside);
  EXPECT_EQ(tree.size(), tree.calcNumNodes()) << "node count bookkeeping broken";
  for (auto it = before.begin_leafs(); it != before.end_leafs(); ++it)
  {
    const octomap::OcTreeNode* n = tree.search(it.getKey());
    if (insideKeys(before, it.getKey(), lo, hi))
      EXPECT_EQ(n, nullptr) << "left inside the box at " << it.getCoordinate();
    else
    {
      ASSERT_NE(n, nullptr) << "lost outside the box at " << it.getCoordinate();
      EXPECT_EQ(n->getLogOdds(), it->getLogOdds());
    }
  }
  EXPECT_EQ(tree.search(0.525, 0.0, 0.0), nullptr);
  ASSERT_NE(tree.search(0.525, 0.5, 0.0), nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(tree.search(0.525, 0.5, 0.0)));
}

TEST(BoxClear, ABoxAroundEverythingEmptiesTheTreeAndAnEmptyTreeStaysEmpty)
{
  octomap::OcTree tree = blockTree();
  EXPECT_GT(clearBox(tree, octomap::point3d(-2, -2, -2), octomap::point3d(2, 2, 2)), 0u);
  EXPECT_EQ(tree.size(), 0u);
  EXPECT_EQ(tree.getRoot(), nullptr);
  EXPECT_EQ(clearBox(tree, octomap::point3d(-1, -1, -1), octomap::point3d(1, 1, 1)), 0u);
  // min == max: the one voxel holding the point.
  octomap::OcTree one = blockTree();
  EXPECT_EQ(clearBox(one, octomap::point3d(0.02f, 0.02f, 0.02f), octomap::point3d(0.02f, 0.02f, 0.02f)), 1u);
  EXPECT_EQ(one.search(0.02, 0.02, 0.02), nullptr);
  EXPECT_NE(one.search(0.07, 0.02, 0.02), nullptr);
}

TEST(BoxClear, InvertedOrNonFiniteBoxesAreRefusedAndChangeNothing)
{
  octomap::OcTree tree = blockTree();
  const std::size_t size = tree.size();
  try
  {
    clearBox(tree, octomap::point3d(0, 1, 0), octomap::point3d(1, 0.5f, 1));
    FAIL() << "min > max accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("y: min 1"), std::string::npos) << e.what();
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(clearBox(tree, octomap::point3d(nan, 0, 0), octomap::point3d(1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(clearBox(tree, octomap::point3d(0, 0, 0), octomap::point3d(1e6f, 1, 1)), std::invalid_argument);
  EXPECT_EQ(tree.size(), size);
}
