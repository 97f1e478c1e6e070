// Round trips and malformed input for octomap_compat_msgs::Octomap <-> liboctomap trees.
#include <gtest/gtest.h>

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include "scd_core/testing/leaf_set.h"
#include "spatial_change_detection/octomap_conversions.h"

#include <cstdint>
#include <string>

namespace scd = spatial_change_detection;

namespace
{
/// A small tree with a pruned occupied block, single occupied and free voxels.
octomap::OcTree makeTree()
{
  octomap::OcTree tree(0.05);
  for (double x = 0.0; x < 0.4; x += 0.05)
    for (double y = 0.0; y < 0.4; y += 0.05)
      for (double z = 0.0; z < 0.4; z += 0.05)
        tree.updateNode(x + 0.01, y + 0.01, z + 0.01, true);
  tree.updateNode(1.0, 1.0, 1.0, true);
  tree.updateNode(-1.0, 0.5, 0.2, false);
  tree.updateInnerOccupancy();
  tree.prune();
  return tree;
}

octomap_compat_msgs::Octomap encode(const octomap::AbstractOcTree& tree, bool binary)
{
  octomap_compat_msgs::Octomap msg;
  std::string error;
  EXPECT_TRUE(scd::treeToMsg(tree, binary, &msg, &error)) << error;
  return msg;
}
}  // namespace

TEST(OctomapConversions, BinaryRoundTripKeepsEveryLeafAndItsState)
{
  const octomap::OcTree tree = makeTree();
  const auto msg = encode(tree, true);
  EXPECT_TRUE(msg.binary);
  EXPECT_EQ(msg.id, "OcTree");
  EXPECT_DOUBLE_EQ(msg.resolution, 0.05);
  std::string error;
  auto back = scd::msgToOcTree(msg, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(scd_test::leafSet(*back), scd_test::leafSet(tree));
}

TEST(OctomapConversions, FullRoundTripKeepsLogOdds)
{
  const octomap::OcTree tree = makeTree();
  const auto msg = encode(tree, false);
  EXPECT_FALSE(msg.binary);
  std::string error;
  auto back = scd::msgToTree(msg, &error);
  ASSERT_TRUE(back) << error;
  auto* octree = dynamic_cast<octomap::OcTree*>(back.get());
  ASSERT_NE(octree, nullptr);
  EXPECT_EQ(scd_test::leafSet(*octree), scd_test::leafSet(tree));
  const auto* node = octree->search(-1.0, 0.5, 0.2);
  ASSERT_NE(node, nullptr);
  EXPECT_FLOAT_EQ(node->getLogOdds(), tree.search(-1.0, 0.5, 0.2)->getLogOdds());
}

TEST(OctomapConversions, FullColorTreeDecodesAsColorTreeAndConvertsToOcTree)
{
  octomap::ColorOcTree color(0.1);
  color.updateNode(0.2, 0.2, 0.2, true)->setColor(255, 0, 0);
  color.updateNode(0.6, 0.2, 0.2, false);
  const auto msg = encode(color, false);
  EXPECT_EQ(msg.id, "ColorOcTree");
  std::string error;
  auto tree = scd::msgToTree(msg, &error);
  ASSERT_TRUE(tree) << error;
  auto* back = dynamic_cast<octomap::ColorOcTree*>(tree.get());
  ASSERT_NE(back, nullptr);
  EXPECT_EQ(back->search(0.2, 0.2, 0.2)->getColor(), octomap::ColorOcTreeNode::Color(255, 0, 0));
  auto octree = scd::msgToOcTree(msg, &error);
  ASSERT_TRUE(octree) << error;
  EXPECT_EQ(scd_test::leafSet(*octree), scd_test::leafSet(color));
}

TEST(OctomapConversions, RefusesUnknownIdEmptyDataAndBadResolution)
{
  auto msg = encode(makeTree(), true);
  std::string error;
  auto unknown = msg;
  unknown.id = "NoSuchOcTree";
  EXPECT_FALSE(scd::msgToTree(unknown, &error));
  EXPECT_NE(error.find("NoSuchOcTree"), std::string::npos) << error;
  auto empty = msg;
  empty.data.clear();
  EXPECT_FALSE(scd::msgToTree(empty, &error));
  EXPECT_NE(error.find("empty"), std::string::npos) << error;
  for (double res : { 0.0, -0.1, std::nan("") })
  {
    auto bad = msg;
    bad.resolution = res;
    EXPECT_FALSE(scd::msgToTree(bad, &error)) << res;
  }
}

TEST(OctomapConversions, RefusesTruncatedGarbageAndTrailingData)
{
  for (bool binary : { true, false })
  {
    const auto msg = encode(makeTree(), binary);
    std::string error;
    auto truncated = msg;
    truncated.data.resize(msg.data.size() / 2);
    EXPECT_FALSE(scd::msgToTree(truncated, &error)) << binary;
    // All bits set: "every child has children" forever; liboctomap alone would exhaust memory.
    auto garbage = msg;
    garbage.data.assign(4096, static_cast<int8_t>(-1));
    EXPECT_FALSE(scd::msgToTree(garbage, &error)) << binary;
    EXPECT_NE(error.find("malformed"), std::string::npos) << error;
    auto trailing = msg;
    trailing.data.push_back(0);
    EXPECT_FALSE(scd::msgToTree(trailing, &error)) << binary;
  }
}

TEST(OctomapConversions, BinaryMessageForColorIdReadsOccupancy)
{
  octomap::ColorOcTree color(0.1);
  color.updateNode(0.2, 0.2, 0.2, true);
  const auto msg = encode(color, true);
  std::string error;
  auto octree = scd::msgToOcTree(msg, &error);
  ASSERT_TRUE(octree) << error;
  EXPECT_TRUE(octree->isNodeOccupied(octree->search(0.2, 0.2, 0.2)));
}
