// Mode 2 (regions vs octree) on hand-built trees, for both implementations.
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

scd::Region region(const std::string& id, const scd::Vec3& min, const scd::Vec3& max, scd::BoxState state)
{
  return { id, "name of " + id, scd::BoundingBox::fromMinMax(min, max, state) };
}

class RegionsMode : public ::testing::TestWithParam<scd::Algorithm>
{
protected:
  void SetUp() override
  {
    target_ = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
    config_ = scd::DetectionConfig::spec();  // SPEC §3 exactly
    config_.algorithm = GetParam();
    config_.volume_threshold_m3 = 0.0;
    config_.missing_ratio = 0.1;
  }
  scd::DetectionResult run(const std::vector<scd::Region>& regions)
  {
    finish(target_.get());
    return scd::detectRegionChanges(regions, *target_, config_);
  }
  std::unique_ptr<octomap::OcTree> target_;
  scd::DetectionConfig config_;
};
}  // namespace

TEST_P(RegionsMode, FreeRegionIntrudedReportsTheOccupiedCellsInsideTheRegionOnly)
{
  fillBox(target_.get(), { 0.5, 0.5, 0.5 }, { 1.0, 0.7, 0.7 }, true);  // sticks out of the region
  const auto result = run({ region("shelf", { 0.2, 0.2, 0.2 }, { 0.8, 0.8, 0.8 }, scd::BoxState::Free) });
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  const scd::Cluster& c = result.clusters[0];
  EXPECT_EQ(c.kind, scd::Kind::Exceeding);
  EXPECT_EQ(c.region_id, "shelf");
  EXPECT_EQ(c.region_name, "name of shelf");
  EXPECT_NEAR(c.max[0], 0.8, 1e-9);
  EXPECT_NEAR(c.volume_m3, 0.3 * 0.2 * 0.2, 1e-9);
  EXPECT_NEAR(c.center[0], 0.65, 1e-9);
}

TEST_P(RegionsMode, FreeRegionStillFreeReportsNothing)
{
  fillBox(target_.get(), { 1.5, 1.5, 1.5 }, { 1.7, 1.7, 1.7 }, true);  // outside the region
  const auto result = run({ region("shelf", { 0.2, 0.2, 0.2 }, { 0.8, 0.8, 0.8 }, scd::BoxState::Free) });
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.clusters.empty());
}

TEST_P(RegionsMode, OccupiedRegionEmptiedIsReportedMissingAsTheRegion)
{
  const auto result = run({ region("box_7", { 1.0, 1.0, 0.0 }, { 1.4, 1.3, 0.3 }, scd::BoxState::Occupied) });
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  const scd::Cluster& c = result.clusters[0];
  EXPECT_EQ(c.kind, scd::Kind::Missing);
  EXPECT_EQ(c.region_id, "box_7");
  EXPECT_NEAR(c.volume_m3, 0.4 * 0.3 * 0.3, 1e-9);
  EXPECT_NEAR(c.center[0], 1.2, 1e-9);
  EXPECT_GT(c.cell_count, 0u);
  EXPECT_TRUE(c.cells.empty());
}

TEST_P(RegionsMode, OccupiedRegionStillOccupiedReportsNothing)
{
  fillBox(target_.get(), { 1.0, 1.0, 0.0 }, { 1.4, 1.3, 0.3 }, true);
  const auto result = run({ region("box_7", { 1.0, 1.0, 0.0 }, { 1.4, 1.3, 0.3 }, scd::BoxState::Occupied) });
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.clusters.empty());
}

TEST_P(RegionsMode, MissingUsesStrictLessThanSoRatioZeroNeverReportsMissing)
{
  config_.missing_ratio = 0.0;
  const auto result = run({ region("box_7", { 1.0, 1.0, 0.0 }, { 1.4, 1.3, 0.3 }, scd::BoxState::Occupied) });
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.clusters.empty());
}

TEST_P(RegionsMode, ExceedingUsesStrictGreaterThan)
{
  // Region = the 8 octants of one 0.4 m cube, one octant occupied: ratio 1/8.
  fillBox(target_.get(), { 0.0, 0.0, 0.0 }, { 0.2, 0.2, 0.2 }, true);
  const auto regions = std::vector<scd::Region>{ region("r", { 0, 0, 0 }, { 0.4, 0.4, 0.4 }, scd::BoxState::Free) };
  config_.exceeding_ratio = 0.125;
  EXPECT_TRUE(run(regions).clusters.empty());
  config_.exceeding_ratio = 0.124;
  EXPECT_EQ(run(regions).clusters.size(), 1u);
}

TEST_P(RegionsMode, NeverObservedRegionIsNotReported)
{
  const auto result = run({ region("far_free", { 5, 5, 5 }, { 6, 6, 6 }, scd::BoxState::Free),
                            region("far_occ", { 7, 5, 5 }, { 8, 6, 6 }, scd::BoxState::Occupied) });
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.clusters.empty());
}

TEST_P(RegionsMode, SearchableBoxCutsRegions)
{
  fillBox(target_.get(), { 0.5, 0.5, 0.5 }, { 0.7, 0.7, 0.7 }, true);
  config_.searchable = scd::SearchableBox{ "world", scd::BoundingBox::fromMinMax({ 0, 0, 0 }, { 0.6, 2, 2 }) };
  const auto result = run({ region("shelf", { 0.2, 0.2, 0.2 }, { 0.8, 0.8, 0.8 }, scd::BoxState::Free),
                            region("outside", { 1.0, 0, 0 }, { 1.4, 0.4, 0.4 }, scd::BoxState::Occupied) });
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  EXPECT_NEAR(result.clusters[0].max[0], 0.6, 1e-9);
  EXPECT_NEAR(result.clusters[0].volume_m3, 0.1 * 0.2 * 0.2, 1e-9);
}

TEST_P(RegionsMode, VolumeFilterAppliesToRegionClusters)
{
  fillBox(target_.get(), { 0.5, 0.5, 0.5 }, { 0.6, 0.6, 0.6 }, true);
  config_.volume_threshold_m3 = 0.002;
  const auto result = run({ region("shelf", { 0.2, 0.2, 0.2 }, { 0.8, 0.8, 0.8 }, scd::BoxState::Free),
                            region("tiny", { 1.0, 1.0, 1.0 }, { 1.1, 1.1, 1.1 }, scd::BoxState::Occupied) });
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.clusters.empty());
}

TEST_P(RegionsMode, InvalidRegionIsAClearError)
{
  for (const scd::Vec3& size : { scd::Vec3{ 0, 1, 1 }, scd::Vec3{ 1, -1, 1 }, scd::Vec3{ 1, 1, std::nan("") } })
  {
    const auto result = run({ { "bad", "", scd::BoundingBox({ 0, 0, 0 }, size, scd::BoxState::Free) } });
    EXPECT_FALSE(result.ok());
    EXPECT_NE(result.error.find("bad"), std::string::npos) << result.error;
  }
  EXPECT_FALSE(run({ region("no-dash", { 0, 0, 0 }, { 1, 1, 1 }, scd::BoxState::Free) }).ok());
}

INSTANTIATE_TEST_SUITE_P(BothAlgorithms, RegionsMode, ::testing::Values(scd::Algorithm::Fast, scd::Algorithm::Thesis),
                         [](const ::testing::TestParamInfo<scd::Algorithm>& info) { return scd::toString(info.param); });
