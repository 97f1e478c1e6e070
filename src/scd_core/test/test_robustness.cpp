// The robust extensions beyond SPEC §3 (tolerance, probability margins, region boundary margin)
// on hand-built trees, for both implementations.
#include <gtest/gtest.h>

#include "scene.h"
#include "scd_core/detection.h"

#include <memory>
#include <string>
#include <vector>

namespace scd = spatial_change_detection;
using scd_test::fillBox;
using scd_test::finish;
using scd_test::freeSpace;

namespace
{
constexpr double kRes = 0.1;

/// Sets every voxel with centre in [min, max) to one log-odds value (weak evidence when small).
void setBox(octomap::OcTree* tree, const scd::Vec3& min, const scd::Vec3& max, float log_odds)
{
  for (double x = min[0] + 0.5 * kRes; x < max[0]; x += kRes)
    for (double y = min[1] + 0.5 * kRes; y < max[1]; y += kRes)
      for (double z = min[2] + 0.5 * kRes; z < max[2]; z += kRes)
        tree->setNodeValue(x, y, z, log_odds, true);
}

class Robustness : public ::testing::TestWithParam<scd::Algorithm>
{
protected:
  void SetUp() override
  {
    model_ = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
    target_ = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  }
  /// SPEC §3 semantics plus whatever the test sets; no volume filter.
  scd::DetectionConfig spec() const
  {
    scd::DetectionConfig c = scd::DetectionConfig::spec();
    c.algorithm = GetParam();
    c.volume_threshold_m3 = 0.0;
    return c;
  }
  std::vector<scd::Cluster> octree(const scd::DetectionConfig& c)
  {
    finish(model_.get());
    finish(target_.get());
    const auto result = scd::detectOctreeChanges(*model_, *target_, c);
    EXPECT_TRUE(result.ok()) << result.error;
    return result.clusters;
  }
  std::vector<scd::Cluster> regions(const std::vector<scd::Region>& r, const scd::DetectionConfig& c)
  {
    finish(target_.get());
    const auto result = scd::detectRegionChanges(r, *target_, c);
    EXPECT_TRUE(result.ok()) << result.error;
    return result.clusters;
  }
  /// A wall (plane x = const, one voxel thick) at x in [x0, x0 + kRes).
  static void wall(octomap::OcTree* tree, double x0) { fillBox(tree, { x0, 0.2, 0.2 }, { x0 + kRes, 1.8, 1.8 }, true); }
  std::unique_ptr<octomap::OcTree> model_, target_;
};

scd::Region region(const std::string& id, const scd::Vec3& min, const scd::Vec3& max, scd::BoxState state)
{
  return { id, id, scd::BoundingBox::fromMinMax(min, max, state) };
}
}  // namespace

TEST_P(Robustness, SurfaceShiftedByOneVoxelIsAChangeWithoutToleranceAndNotWithAVoxelOfIt)
{
  wall(model_.get(), 1.0);
  wall(target_.get(), 1.1);  // the same wall seen 0.1 m further: a calibration error
  auto c = spec();
  const auto strict = octree(c);
  ASSERT_EQ(strict.size(), 2u);  // SPEC: the whole wall is exceeding at x 1.1 and missing at 1.0
  EXPECT_EQ(strict[0].kind, scd::Kind::Exceeding);
  EXPECT_EQ(strict[1].kind, scd::Kind::Missing);
  c.tolerance_m = kRes;
  EXPECT_TRUE(octree(c).empty());
  c.tolerance_m = 0.5 * kRes;  // rounded up to whole voxels
  EXPECT_TRUE(octree(c).empty());
}

TEST_P(Robustness, SurfaceShiftedByTwoVoxelsNeedsTwoVoxelsOfTolerance)
{
  wall(model_.get(), 1.0);
  wall(target_.get(), 1.2);
  auto c = spec();
  c.tolerance_m = kRes;
  EXPECT_EQ(octree(c).size(), 2u);
  c.tolerance_m = 1.5 * kRes;
  EXPECT_TRUE(octree(c).empty());
}

TEST_P(Robustness, ABoxAddedInFreeSpaceIsFoundWholeWithTolerance)
{
  wall(model_.get(), 1.5);
  wall(target_.get(), 1.5);
  fillBox(target_.get(), { 0.4, 0.4, 0.4 }, { 0.7, 0.7, 0.7 }, true);  // 0.8 m from the wall
  auto c = spec();
  c.tolerance_m = 2 * kRes;
  const auto clusters = octree(c);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].kind, scd::Kind::Exceeding);
  EXPECT_NEAR(clusters[0].volume_m3, 0.027, 1e-9);
}

// Leaves are judged whole: a pruned 0.2 m leaf reaching into the ring goes with it.
TEST_P(Robustness, ABoxAddedAgainstAWallLosesOnlyTheLeavesWithinTheTolerance)
{
  wall(model_.get(), 1.0);
  wall(target_.get(), 1.0);
  fillBox(target_.get(), { 0.6, 0.4, 0.4 }, { 1.0, 0.7, 0.7 }, true);  // touches the wall
  auto c = spec();
  c.tolerance_m = kRes;
  const auto clusters = octree(c);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_NEAR(clusters[0].max[0], 0.9, 1e-9);  // the layer touching the wall is vetoed
  EXPECT_NEAR(clusters[0].min[0], 0.6, 1e-9);
  EXPECT_GE(clusters[0].volume_m3, 0.2 * 0.3 * 0.3 - 1e-9);
  EXPECT_LE(clusters[0].volume_m3, 0.3 * 0.3 * 0.3 + 1e-9);
}

TEST_P(Robustness, MissingWithToleranceNeedsNoTargetSurfaceNearby)
{
  fillBox(model_.get(), { 0.4, 0.4, 0.4 }, { 0.7, 0.7, 0.7 }, true);  // a box, gone in the target
  auto c = spec();
  c.tolerance_m = kRes;
  auto clusters = octree(c);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].kind, scd::Kind::Missing);
  EXPECT_NEAR(clusters[0].volume_m3, 0.027, 1e-9);
  fillBox(target_.get(), { 0.7, 0.4, 0.4 }, { 0.8, 0.7, 0.7 }, true);  // a layer right next to it
  clusters = octree(c);
  // The box minus its layer within the tolerance of the new one (which is itself within the
  // tolerance of the old box, so it is not exceeding).
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].kind, scd::Kind::Missing);
  EXPECT_NEAR(clusters[0].volume_m3, 0.018, 1e-9);
}

TEST_P(Robustness, WeaklyObservedFreeCellIsNoEvidence)
{
  setBox(model_.get(), { 0.4, 0.4, 0.4 }, { 0.7, 0.7, 0.7 }, octomap::logodds(0.4));  // one miss
  fillBox(target_.get(), { 0.4, 0.4, 0.4 }, { 0.7, 0.7, 0.7 }, true);
  auto c = spec();
  EXPECT_EQ(octree(c).size(), 1u);  // SPEC: any free leaf is evidence
  c.free_max_probability = 0.35;
  EXPECT_TRUE(octree(c).empty());  // p = 0.4 is too weak: unknown
  c.free_max_probability = 0.45;
  EXPECT_EQ(octree(c).size(), 1u);
}

TEST_P(Robustness, WeaklyObservedOccupiedCellIsNoEvidence)
{
  setBox(target_.get(), { 0.4, 0.4, 0.4 }, { 0.7, 0.7, 0.7 }, octomap::logodds(0.55));
  auto c = spec();
  EXPECT_EQ(octree(c).size(), 1u);
  c.occupied_min_probability = 0.6;
  EXPECT_TRUE(octree(c).empty());
}

TEST_P(Robustness, WeaklyOccupiedLeafStillBlocksAsAPossibleSurface)
{
  wall(target_.get(), 1.1);
  setBox(model_.get(), { 1.0, 0.2, 0.2 }, { 1.1, 1.8, 1.8 }, octomap::logodds(0.55));  // weak wall
  auto c = spec();
  c.tolerance_m = kRes;
  c.occupied_min_probability = 0.6;
  EXPECT_TRUE(octree(c).empty());
}

TEST_P(Robustness, FreeRegionIgnoresANeighbourLeakingInByLessThanTheTolerance)
{
  const auto shelf = std::vector<scd::Region>{ region("shelf", { 0.2, 0.2, 0.2 }, { 0.8, 0.8, 0.8 }, scd::BoxState::Free) };
  fillBox(target_.get(), { 0.7, 0.3, 0.3 }, { 1.0, 0.7, 0.7 }, true);  // next box, 0.1 m into the region
  auto c = spec();
  EXPECT_EQ(regions(shelf, c).size(), 1u);
  c.tolerance_m = kRes;
  EXPECT_TRUE(regions(shelf, c).empty());
  fillBox(target_.get(), { 0.4, 0.4, 0.4 }, { 0.5, 0.5, 0.5 }, true);  // a real intrusion inside
  const auto clusters = regions(shelf, c);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_NEAR(clusters[0].volume_m3, 0.001, 1e-9);
  EXPECT_NEAR(clusters[0].center[0], 0.45, 1e-9);
}

TEST_P(Robustness, OccupiedRegionIgnoresTheShelfItStoodOn)
{
  const auto box = std::vector<scd::Region>{ region("box", { 1.0, 1.0, 0.2 }, { 1.4, 1.3, 0.6 }, scd::BoxState::Occupied) };
  fillBox(target_.get(), { 0.8, 0.8, 0.1 }, { 1.6, 1.6, 0.3 }, true);  // shelf top, 0.1 m into the region
  auto c = spec();
  c.missing_ratio = 0.05;
  EXPECT_TRUE(regions(box, c).empty());  // the shelf's 12 voxels are >= 1/4 of the known leaves
  c.tolerance_m = kRes;
  const auto clusters = regions(box, c);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].kind, scd::Kind::Missing);
  EXPECT_NEAR(clusters[0].volume_m3, 0.4 * 0.3 * 0.4, 1e-9);  // the region as given
}

TEST_P(Robustness, RegionThinnerThanTwiceTheToleranceIsNotChecked)
{
  const auto thin = std::vector<scd::Region>{ region("thin", { 0.2, 0.2, 0.2 }, { 0.8, 0.8, 0.42 }, scd::BoxState::Free) };
  fillBox(target_.get(), { 0.4, 0.4, 0.3 }, { 0.5, 0.5, 0.4 }, true);
  auto c = spec();
  c.tolerance_m = 0.11;  // 0.22 m thick: nothing left
  EXPECT_TRUE(regions(thin, c).empty());
  c.tolerance_m = 0.05;
  EXPECT_EQ(regions(thin, c).size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(BothAlgorithms, Robustness, ::testing::Values(scd::Algorithm::Fast, scd::Algorithm::Thesis),
                         [](const ::testing::TestParamInfo<scd::Algorithm>& info) { return scd::toString(info.param); });

TEST(DetectionConfig, SpecPresetIsTheExactSpecAndTheDefaultsAreRobust)
{
  const scd::DetectionConfig spec = scd::DetectionConfig::spec(), robust;
  EXPECT_EQ(spec.tolerance_m, 0.0);
  EXPECT_EQ(spec.free_max_probability, 1.0);
  EXPECT_EQ(spec.occupied_min_probability, 0.0);
  EXPECT_EQ(spec.exceeding_ratio, 0.0);
  EXPECT_EQ(spec.missing_ratio, 0.0);
  EXPECT_TRUE(spec.validate().empty());
  EXPECT_EQ(spec.registration_max_shift_m, 0.0);
  EXPECT_FALSE(spec.extent_center);
  EXPECT_TRUE(robust.extent_center);
  EXPECT_GT(robust.tolerance_m, 0.0);
  EXPECT_TRUE(robust.validate().empty());
}

TEST(DetectionConfig, NewFieldsAreValidated)
{
  scd::DetectionConfig c;
  c.tolerance_m = -0.01;
  EXPECT_NE(c.validate().find("tolerance_m"), std::string::npos);
  c = scd::DetectionConfig();
  c.free_max_probability = 1.5;
  EXPECT_NE(c.validate().find("free_max_probability"), std::string::npos);
  c = scd::DetectionConfig();
  c.occupied_min_probability = std::nan("");
  EXPECT_NE(c.validate().find("occupied_min_probability"), std::string::npos);
  c = scd::DetectionConfig();
  c.registration_max_shift_m = -0.1;
  EXPECT_NE(c.validate().find("registration_max_shift_m"), std::string::npos);
}
