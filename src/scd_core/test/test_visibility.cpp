// The line-of-sight test (visibility.h) and what it changes in octree-mode detection: free space
// a tree only "saw" past an occluder is no evidence of a change.
#include <gtest/gtest.h>

#include "scene.h"
#include "scd_core/detection.h"
#include "scd_core/visibility.h"

#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace scd = spatial_change_detection;

namespace
{
constexpr double kRes = 0.1;
const std::vector<scd::Vec3> kCamera = { { 0.05, 1.05, 1.05 } };

std::size_t countOf(const scd::DetectionResult& r, scd::Kind kind)
{
  std::size_t n = 0;
  for (const scd::Cluster& c : r.clusters)
    n += c.kind == kind ? 1 : 0;
  return n;
}

std::unique_ptr<octomap::OcTree> roomWithWall(double wall_x)
{
  auto tree = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  scd_test::fillBox(tree.get(), { wall_x, 0.6, 0.6 }, { wall_x + kRes, 1.6, 1.6 }, true);
  scd_test::finish(tree.get());
  return tree;
}
}  // namespace

TEST(Visibility, CellBehindAnOccupiedWallIsNotVisibleFromTheCamera)
{
  const auto tree = roomWithWall(0.8);
  const auto kept = scd::visibleCells({ scd_test::cellAt(*tree, 1.55, 1.05, 1.05) }, *tree, kCamera, scd::EvidenceRule());
  EXPECT_TRUE(kept.empty());
}

TEST(Visibility, CellInOpenFreeSpaceIsVisible)
{
  auto tree = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  scd_test::finish(tree.get());
  const auto kept = scd::visibleCells({ scd_test::cellAt(*tree, 1.55, 1.05, 1.05) }, *tree, kCamera, scd::EvidenceRule());
  EXPECT_EQ(kept.size(), 1u);
}

TEST(Visibility, BlockerNextToTheCellDoesNotHideIt)
{
  // The wall is one voxel in front of the cell: a surface's own neighbour, not an occluder.
  const auto tree = roomWithWall(1.4);
  const auto kept = scd::visibleCells({ scd_test::cellAt(*tree, 1.55, 1.05, 1.05) }, *tree, kCamera, scd::EvidenceRule());
  EXPECT_EQ(kept.size(), 1u);
}

TEST(Visibility, OneClearViewpointIsEnough)
{
  const auto tree = roomWithWall(0.8);
  const std::vector<scd::Vec3> two = { kCamera[0], { 1.55, 1.95, 1.05 } };  // the second looks down past the wall
  const auto kept = scd::visibleCells({ scd_test::cellAt(*tree, 1.55, 1.05, 1.05) }, *tree, two, scd::EvidenceRule());
  EXPECT_EQ(kept.size(), 1u);
}

TEST(Visibility, ViewpointOutsideTheTreeRangeKeepsEveryCell)
{
  const auto tree = roomWithWall(0.8);
  const std::vector<scd::Vec3> far_away = { { 1e7, 0, 0 } };
  const auto kept = scd::visibleCells({ scd_test::cellAt(*tree, 1.55, 1.05, 1.05) }, *tree, far_away, scd::EvidenceRule());
  EXPECT_EQ(kept.size(), 1u);
}

TEST(Visibility, OccupiedLeafBelowTheEvidenceMarginDoesNotBlock)
{
  auto tree = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  for (double y = 0.65; y < 1.6; y += kRes)
    for (double z = 0.65; z < 1.6; z += kRes)
      tree->setNodeValue(0.85, y, z, 0.2f, true);  // occupied, but P = 0.55 only
  scd_test::finish(tree.get());
  const auto rule = scd::EvidenceRule::fromProbabilities(0.45, 0.6);
  const auto kept = scd::visibleCells({ scd_test::cellAt(*tree, 1.55, 1.05, 1.05) }, *tree, kCamera, rule);
  EXPECT_EQ(kept.size(), 1u);
}

// A box taken away in the target, while a new box in front hides it from the camera: the target
// calls the old place free only because rays grazed past the new box (a real Kinect pair does
// this at the far side of a new object). With the camera position, that is not "missing".
TEST(Visibility, MissingCellsHiddenByTheTargetsOwnOccluderAreNotReported)
{
  auto model = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  auto target = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  scd_test::fillBox(model.get(), { 1.4, 0.9, 0.9 }, { 1.7, 1.2, 1.2 }, true);   // the old box
  scd_test::fillBox(target.get(), { 0.6, 0.7, 0.7 }, { 0.9, 1.4, 1.4 }, true);  // the new box, in front of it
  scd_test::finish(model.get());
  scd_test::finish(target.get());
  scd::DetectionConfig config = scd::DetectionConfig::spec();
  config.volume_threshold_m3 = 0.0;
  const auto blind = scd::detectOctreeChanges(*model, *target, config);
  ASSERT_TRUE(blind.ok()) << blind.error;
  EXPECT_EQ(countOf(blind, scd::Kind::Missing), 1u);

  config.viewpoints_m = kCamera;
  const auto seen = scd::detectOctreeChanges(*model, *target, config);
  ASSERT_TRUE(seen.ok()) << seen.error;
  EXPECT_EQ(countOf(seen, scd::Kind::Missing), 0u);
  EXPECT_EQ(countOf(seen, scd::Kind::Exceeding), 1u);  // the new box is in plain view of the model
}

TEST(Visibility, NonFiniteViewpointIsRejectedByValidate)
{
  scd::DetectionConfig config;
  config.viewpoints_m = { { 0.0, std::nan(""), 0.0 } };
  EXPECT_NE(config.validate().find("viewpoints_m"), std::string::npos);
}
