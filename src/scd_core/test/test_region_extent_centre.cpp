// Regions mode: the extent centre of an exceeding cluster takes its bottom down to the support
// under the free region (setRegionExtentCenter), for both implementations.
#include <gtest/gtest.h>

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

class RegionExtentCentre : public ::testing::TestWithParam<scd::Algorithm>
{
protected:
  scd::DetectionResult run(octomap::OcTree* target, const scd::Vec3& region_min)
  {
    finish(target);
    scd::DetectionConfig c;
    c.algorithm = GetParam();
    c.tolerance_m = kRes;  // the region's inside ends a voxel above its floor
    c.min_extent_m = c.min_width_m = 0.0;
    c.min_cells = 0;
    const scd::Region level{ "level", "level 0",
                             scd::BoundingBox::fromMinMax(region_min, { 1.5, 1.5, 1.0 }, scd::BoxState::Free) };
    return scd::detectRegionChanges({ level }, *target, c);
  }
};

/// A shelf z 0.4-0.5 and on it a box x 0.6-1.2, y 0.8-1.2, z 0.5-0.8 seen on its front and top.
std::unique_ptr<octomap::OcTree> boxOnAShelf()
{
  auto tree = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  fillBox(tree.get(), { 0.2, 0.2, 0.4 }, { 1.8, 1.8, 0.5 }, true);
  for (double x = 0.65; x < 1.2; x += kRes)
    for (double y = 0.85; y < 1.2; y += kRes)
      for (double z = 0.55; z < 0.7; z += kRes)
        tree->deleteNode(x, y, z);
  fillBox(tree.get(), { 0.6, 0.8, 0.5 }, { 1.2, 0.9, 0.8 }, true);
  fillBox(tree.get(), { 0.6, 0.8, 0.7 }, { 1.2, 1.2, 0.8 }, true);
  return tree;
}
}  // namespace

TEST_P(RegionExtentCentre, TheBottomOfANewBoxGoesDownToTheShelfUnderTheRegion)
{
  // The region starts 3 cm above the shelf; shrunk by the tolerance, its inside starts at 0.63,
  // so the cells start at the voxel 0.6-0.7. Below them, through the front face, the first voxel
  // under the region's floor is the shelf's (centre 0.45); the top voxel's centre is 0.75.
  auto target = boxOnAShelf();
  const auto result = run(target.get(), { 0.3, 0.5, 0.53 });
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  const scd::Cluster& c = result.clusters[0];
  EXPECT_NEAR(c.min[2], 0.6, 1e-9);
  EXPECT_NEAR(c.center[2], 0.6, 1e-9);  // (0.45 + 0.75) / 2, not the bounds' 0.7
  EXPECT_NEAR(c.center[0], 0.9, 1e-9);
}

TEST_P(RegionExtentCentre, AClusterWithNothingUnderItKeepsTheMiddleOfItsBounds)
{
  // A block hanging in the region (nothing occupied below it): no support.
  auto target = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  fillBox(target.get(), { 0.6, 0.8, 0.7 }, { 1.2, 1.2, 0.9 }, true);
  const auto result = run(target.get(), { 0.3, 0.5, 0.53 });
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  const scd::Cluster& c = result.clusters[0];
  EXPECT_NEAR(c.center[2], 0.5 * (c.min[2] + c.max[2]), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(BothAlgorithms, RegionExtentCentre,
                         ::testing::Values(scd::Algorithm::Fast, scd::Algorithm::Thesis),
                         [](const ::testing::TestParamInfo<scd::Algorithm>& info) { return scd::toString(info.param); });
