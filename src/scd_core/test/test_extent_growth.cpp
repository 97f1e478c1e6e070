// The extent of a cluster's object past its inconsistent cells (DetectionConfig::
// extent_growth_max_m), for both implementations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "scene.h"
#include "scd_core/detection.h"

namespace scd = spatial_change_detection;
using scd_test::fillBox;
using scd_test::finish;
using scd_test::freeSpace;

namespace
{
constexpr double kRes = 0.1;

class ExtentGrowth : public ::testing::TestWithParam<scd::Algorithm>
{
protected:
  /// The defaults with no tolerance ring unless a test sets one; growth as given.
  scd::DetectionConfig config(double growth_m) const
  {
    scd::DetectionConfig c;
    c.algorithm = GetParam();
    c.tolerance_m = 0.0;
    c.exceeding_firm_free_min_fraction = 0.0;
    c.min_extent_m = c.min_width_m = 0.0;
    c.min_cells = 0;
    c.extent_growth_max_m = growth_m;
    return c;
  }
};

/// A shelf (z 0.4-0.5) in both trees, over free space.
void shelves(octomap::OcTree* model, octomap::OcTree* target)
{
  for (auto* tree : { model, target })
    fillBox(tree, { 0.2, 0.2, 0.4 }, { 1.8, 1.8, 0.5 }, true);
}

/// A box x 0.6-1.2, y 0.8-1.2, z 0.5-0.8 seen on its front (-y) face and top: inside unknown.
void boxSeenFromTheFront(octomap::OcTree* tree)
{
  for (double x = 0.65; x < 1.2; x += kRes)
    for (double y = 0.85; y < 1.2; y += kRes)
      for (double z = 0.55; z < 0.7; z += kRes)
        tree->deleteNode(x, y, z);
  fillBox(tree, { 0.6, 0.8, 0.5 }, { 1.2, 0.9, 0.8 }, true);  // front face
  fillBox(tree, { 0.6, 0.8, 0.7 }, { 1.2, 1.2, 0.8 }, true);  // top face
}

struct Hole
{
  scd::Vec3 min, max;
};

/// Free space over [0, 2)^3 except the holes, which stay unknown (never observed). Built by
/// leaving them out rather than deleting nodes: liboctomap 1.9 asserts when a deletion empties an
/// inner node.
std::unique_ptr<octomap::OcTree> freeSpaceWithHoles(const std::vector<Hole>& holes)
{
  auto tree = std::make_unique<octomap::OcTree>(kRes);
  auto inside = [](const Hole& h, double x, double y, double z) {
    return x > h.min[0] && x < h.max[0] && y > h.min[1] && y < h.max[1] && z > h.min[2] && z < h.max[2];
  };
  for (double x = 0.5 * kRes; x < 2.0; x += kRes)
    for (double y = 0.5 * kRes; y < 2.0; y += kRes)
      for (double z = 0.5 * kRes; z < 2.0; z += kRes)
        if (std::none_of(holes.begin(), holes.end(), [&](const Hole& h) { return inside(h, x, y, z); }))
          tree->setNodeValue(x, y, z, tree->getClampingThresMinLog(), true);
  return tree;
}

TEST_P(ExtentGrowth, AMissingBoxTheTargetSawOnlyInFrontReachesBackOverTheModelsTop)
{
  // The target sees through the box's front face to the shelf, but never looked over its top
  // (nothing behind it returned a ray): the top face is unknown there, the front face free.
  auto model = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  auto target = freeSpaceWithHoles({ { { 0.6, 0.9, 0.5 }, { 1.2, 1.2, 0.8 } } });
  shelves(model.get(), target.get());
  boxSeenFromTheFront(model.get());
  finish(model.get());
  finish(target.get());
  const auto cells = scd::detectOctreeChanges(*model, *target, config(0.0));
  const auto grown = scd::detectOctreeChanges(*model, *target, config(0.3));
  ASSERT_EQ(cells.clusters.size(), 1u);
  ASSERT_EQ(grown.clusters.size(), 1u);
  EXPECT_EQ(grown.clusters[0].kind, scd::Kind::Missing);
  EXPECT_NEAR(cells.clusters[0].max[1], 0.9, 1e-9);  // the front face only
  EXPECT_NEAR(grown.clusters[0].max[1], 1.2, 1e-9);  // the box's back edge
  EXPECT_NEAR(grown.clusters[0].center[1], 1.0, 1e-9);
  EXPECT_NEAR(grown.clusters[0].center[0], 0.9, 1e-9);
  // The evidence is unchanged: same cells, same volume.
  EXPECT_EQ(grown.clusters[0].cells, cells.clusters[0].cells);
  EXPECT_DOUBLE_EQ(grown.clusters[0].volume_m3, cells.clusters[0].volume_m3);
}

TEST_P(ExtentGrowth, ANewBoxBesideAnUnchangedOneRegainsTheBandTheToleranceRingVetoed)
{
  // An unchanged box (x 0.2-0.6) in both trees; a new one added against it (x 0.6-1.2), seen
  // from the front and top.
  auto model = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 }), target = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  shelves(model.get(), target.get());
  for (auto* tree : { model.get(), target.get() })
    fillBox(tree, { 0.2, 0.8, 0.5 }, { 0.6, 1.2, 0.8 }, true);
  boxSeenFromTheFront(target.get());  // hollow: a solid one would prune into one leaf with the shelf
  finish(model.get());
  finish(target.get());
  scd::DetectionConfig c = config(0.0);
  c.tolerance_m = kRes;
  const auto cells = scd::detectOctreeChanges(*model, *target, c);
  c.extent_growth_max_m = 0.3;
  const auto grown = scd::detectOctreeChanges(*model, *target, c);
  ASSERT_EQ(cells.clusters.size(), 1u);
  ASSERT_EQ(grown.clusters.size(), 1u);
  EXPECT_NEAR(cells.clusters[0].min[0], 0.7, 1e-9);  // the ring took the voxel beside the old box
  EXPECT_NEAR(grown.clusters[0].min[0], 0.6, 1e-9);  // not into the old box: occupied in both
  EXPECT_NEAR(grown.clusters[0].max[0], 1.2, 1e-9);
  EXPECT_NEAR(grown.clusters[0].center[0], 0.9, 1e-9);
  EXPECT_NEAR(grown.clusters[0].min[2], cells.clusters[0].min[2], 1e-9);  // the bottom stays the support's
}

TEST_P(ExtentGrowth, AShiftedPostBesideTheBoxDoesNotLeadTheBoundsUp)
{
  // A post (1.5 m tall) touches the new box; the target measured it one voxel off the model's,
  // so its surface is occupied in the target and free in the model all the way up (the ring
  // vetoes it). The bounds may take the post's column beside the box, not its height.
  auto model = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 }), target = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  shelves(model.get(), target.get());
  fillBox(model.get(), { 1.3, 0.8, 0.5 }, { 1.4, 0.9, 1.5 }, true);
  fillBox(target.get(), { 1.2, 0.8, 0.5 }, { 1.3, 0.9, 1.5 }, true);
  boxSeenFromTheFront(target.get());
  finish(model.get());
  finish(target.get());
  scd::DetectionConfig c = config(0.3);
  c.tolerance_m = kRes;
  const auto grown = scd::detectOctreeChanges(*model, *target, c);
  ASSERT_EQ(grown.clusters.size(), 1u);
  EXPECT_NEAR(grown.clusters[0].max[2], 0.8, 1e-9);
  EXPECT_NEAR(grown.clusters[0].max[0], 1.3, 1e-9);
}

TEST_P(ExtentGrowth, GrowthStopsAfterTheGivenDistance)
{
  // A long own-only surface (unknown in the model) runs on from a new block: the bounds follow it
  // for 0.3 m only.
  auto model = freeSpaceWithHoles({ { { 0.5, 0.5, 0.5 }, { 1.8, 0.6, 0.6 } } });
  auto target = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  fillBox(target.get(), { 0.2, 0.5, 0.5 }, { 0.5, 0.8, 0.8 }, true);
  fillBox(target.get(), { 0.5, 0.5, 0.5 }, { 1.8, 0.6, 0.6 }, true);
  finish(model.get());
  finish(target.get());
  const auto grown = scd::detectOctreeChanges(*model, *target, config(0.3));
  ASSERT_EQ(grown.clusters.size(), 1u);
  EXPECT_NEAR(grown.clusters[0].max[0], 0.8, 1e-9);
  EXPECT_NEAR(grown.clusters[0].center[0], 0.5, 1e-9);
}

TEST_P(ExtentGrowth, OffBySpecAndNegativeOrNaNIsRejected)
{
  EXPECT_EQ(scd::DetectionConfig::spec().extent_growth_max_m, 0.0);
  scd::DetectionConfig c = config(-0.1);
  EXPECT_NE(c.validate().find("extent_growth_max_m"), std::string::npos);
  c.extent_growth_max_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(c.validate().find("extent_growth_max_m"), std::string::npos);
  c.extent_growth_max_m = 0.0;
  EXPECT_EQ(c.validate(), "");
}

TEST_P(ExtentGrowth, GrowthTakesASpeckTheSizeFilterDropped)
{
  // A new block, a voxel the model never saw, then a speck the size filter drops: no cluster of
  // its own, so the block's bounds take it (a cluster's cells would join it instead, below).
  auto model = freeSpaceWithHoles({ { { 0.5, 0.5, 0.5 }, { 0.6, 0.6, 0.6 } } });
  auto target = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  fillBox(target.get(), { 0.2, 0.5, 0.5 }, { 0.5, 0.8, 0.8 }, true);
  fillBox(target.get(), { 0.5, 0.5, 0.5 }, { 0.7, 0.6, 0.6 }, true);
  finish(model.get());
  finish(target.get());
  scd::DetectionConfig c = config(0.3);
  c.min_cells = 5;
  const auto result = scd::detectOctreeChanges(*model, *target, c);
  ASSERT_EQ(result.clusters.size(), 1u);
  EXPECT_NEAR(result.clusters[0].max[0], 0.7, 1e-9);
  EXPECT_NEAR(result.clusters[0].volume_m3, 0.3 * 0.3 * 0.3, 1e-9);  // the block's cells only
}

TEST_P(ExtentGrowth, PiecesAnOccluderSplitAreOneCluster)
{
  // A post in front hid a strip of the place (x 0.8-0.9) from the model: the new box there comes
  // in two pieces, joined by its own surface in that strip.
  auto model = freeSpaceWithHoles({ { { 0.8, 0.8, 0.5 }, { 0.9, 1.2, 0.8 } } });
  auto target = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  shelves(model.get(), target.get());
  boxSeenFromTheFront(target.get());
  finish(model.get());
  finish(target.get());
  const auto pieces = scd::detectOctreeChanges(*model, *target, config(0.0));
  const auto joined = scd::detectOctreeChanges(*model, *target, config(0.3));
  ASSERT_EQ(pieces.clusters.size(), 2u);
  ASSERT_EQ(joined.clusters.size(), 1u);
  const scd::Cluster& box = joined.clusters[0];
  EXPECT_EQ(box.cell_count, pieces.clusters[0].cell_count + pieces.clusters[1].cell_count);
  EXPECT_DOUBLE_EQ(box.volume_m3, pieces.clusters[0].volume_m3 + pieces.clusters[1].volume_m3);
  EXPECT_NEAR(box.min[0], 0.6, 1e-9);
  EXPECT_NEAR(box.max[0], 1.2, 1e-9);
  EXPECT_NEAR(box.center[0], 0.9, 1e-9);
}

TEST(ExtentGrowthProfiles, OnForTheRobotOffForAFixedCamera)
{
  // A fixed camera's new objects hide the table behind them from the target: a removed object's
  // growth would follow that shadow.
  scd::DetectionConfig c;
  ASSERT_TRUE(scd::DetectionConfig::profile("fixed-camera", &c));
  EXPECT_EQ(c.extent_growth_max_m, 0.0);
  ASSERT_TRUE(scd::DetectionConfig::profile("robot", &c));
  EXPECT_EQ(c.extent_growth_max_m, scd::DetectionConfig().extent_growth_max_m);
  EXPECT_GT(c.extent_growth_max_m, 0.0);
}

INSTANTIATE_TEST_SUITE_P(BothAlgorithms, ExtentGrowth, ::testing::Values(scd::Algorithm::Fast, scd::Algorithm::Thesis),
                         [](const ::testing::TestParamInfo<scd::Algorithm>& info) { return scd::toString(info.param); });

}  // namespace
