// Mode 1 (octree vs octree) on hand-built trees, for both implementations.
#include <gtest/gtest.h>

#include "scene.h"
#include "scd_core/detection.h"

#include <memory>
#include <string>

namespace scd = spatial_change_detection;
using scd_test::fillBox;
using scd_test::finish;
using scd_test::freeSpace;

namespace
{
constexpr double kRes = 0.1;

class OctreeMode : public ::testing::TestWithParam<scd::Algorithm>
{
protected:
  /// SPEC §3 exactly: these tests pin the specified semantics (the robust defaults are tested
  /// in test_robustness.cpp).
  scd::DetectionConfig config() const
  {
    scd::DetectionConfig c = scd::DetectionConfig::spec();
    c.algorithm = GetParam();
    c.volume_threshold_m3 = 0.0;
    return c;
  }
  /// A 2 m cube of observed free space.
  static std::unique_ptr<octomap::OcTree> room() { return freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 }); }
  scd::DetectionResult run(octomap::OcTree* model, octomap::OcTree* target, const scd::DetectionConfig& c) const
  {
    finish(model);
    finish(target);
    return scd::detectOctreeChanges(*model, *target, c);
  }
};

void expectVec(const scd::Vec3& actual, const scd::Vec3& expected, double tol = 1e-9)
{
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(actual[i], expected[i], tol) << "axis " << i;
}
}  // namespace

TEST_P(OctreeMode, BoxAddedIsOneExceedingClusterWithCentreVolumeAndBounds)
{
  auto model = room(), target = room();
  fillBox(target.get(), { 0.4, 0.4, 0.4 }, { 0.8, 0.8, 0.8 }, true);
  const auto result = run(model.get(), target.get(), config());
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  const scd::Cluster& c = result.clusters[0];
  EXPECT_EQ(c.kind, scd::Kind::Exceeding);
  EXPECT_NEAR(c.volume_m3, 0.064, 1e-9);
  expectVec(c.center, { 0.6, 0.6, 0.6 });
  expectVec(c.min, { 0.4, 0.4, 0.4 });
  expectVec(c.max, { 0.8, 0.8, 0.8 });
  EXPECT_EQ(c.cell_count, c.cells.size());
  EXPECT_TRUE(c.region_id.empty());
}

TEST_P(OctreeMode, BoxRemovedIsOneMissingCluster)
{
  auto model = room(), target = room();
  fillBox(model.get(), { 1.0, 0.2, 0.0 }, { 1.3, 0.5, 0.3 }, true);
  const auto result = run(model.get(), target.get(), config());
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  EXPECT_EQ(result.clusters[0].kind, scd::Kind::Missing);
  EXPECT_NEAR(result.clusters[0].volume_m3, 0.027, 1e-9);
  expectVec(result.clusters[0].center, { 1.15, 0.35, 0.15 });
}

TEST_P(OctreeMode, BoxMovedIsExceedingAtNewPlaceAndMissingAtOldPlace)
{
  auto model = room(), target = room();
  fillBox(model.get(), { 0.2, 0.2, 0.2 }, { 0.5, 0.5, 0.5 }, true);
  fillBox(target.get(), { 1.2, 0.2, 0.2 }, { 1.5, 0.5, 0.5 }, true);
  const auto result = run(model.get(), target.get(), config());
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 2u);
  EXPECT_EQ(result.clusters[0].kind, scd::Kind::Exceeding);
  expectVec(result.clusters[0].center, { 1.35, 0.35, 0.35 });
  EXPECT_EQ(result.clusters[1].kind, scd::Kind::Missing);
  expectVec(result.clusters[1].center, { 0.35, 0.35, 0.35 });
}

TEST_P(OctreeMode, UnchangedSceneReportsNothing)
{
  auto model = room(), target = room();
  fillBox(model.get(), { 0.4, 0.4, 0.4 }, { 0.8, 0.8, 0.8 }, true);
  fillBox(target.get(), { 0.4, 0.4, 0.4 }, { 0.8, 0.8, 0.8 }, true);
  const auto result = run(model.get(), target.get(), config());
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.clusters.empty());
}

// Target: one pruned 0.8 m leaf. Model: the same cube as eight 0.4 m leaves, the lower four
// occupied. The occupation ratio is over the eight overlapping model leaves: 4/8 = 0.5.
TEST_P(OctreeMode, PrunedCoarseTargetLeafCountsAllFineModelLeavesInside)
{
  auto model = room(), target = room();
  fillBox(target.get(), { 0, 0, 0 }, { 0.8, 0.8, 0.8 }, true);
  fillBox(model.get(), { 0, 0, 0 }, { 0.8, 0.8, 0.4 }, true);
  auto c = config();
  c.exceeding_ratio = 0.5;
  auto result = run(model.get(), target.get(), c);
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  EXPECT_EQ(result.clusters[0].kind, scd::Kind::Exceeding);
  ASSERT_EQ(result.clusters[0].cells.size(), 1u);  // the whole coarse leaf
  EXPECT_EQ(result.clusters[0].cells[0].depth, 13);
  EXPECT_NEAR(result.clusters[0].volume_m3, 0.512, 1e-9);
  c.exceeding_ratio = 0.49;
  result = scd::detectOctreeChanges(*model, *target, c);
  EXPECT_TRUE(result.clusters.empty());
}

// The reverse: each fine occupied model leaf lies under the one coarse occupied target leaf.
TEST_P(OctreeMode, FineModelLeavesUnderACoarseOccupiedTargetLeafAreNotMissing)
{
  auto model = room(), target = room();
  fillBox(target.get(), { 0, 0, 0 }, { 0.8, 0.8, 0.8 }, true);
  fillBox(model.get(), { 0, 0, 0 }, { 0.8, 0.8, 0.4 }, true);
  const auto result = run(model.get(), target.get(), config());
  ASSERT_TRUE(result.ok()) << result.error;
  for (const auto& cluster : result.clusters)
    EXPECT_NE(cluster.kind, scd::Kind::Missing);
}

// Fine occupied target leaves inside one coarse free model leaf: each is exceeding.
TEST_P(OctreeMode, FineTargetLeavesInsideACoarseFreeModelLeafAreExceeding)
{
  auto model = room(), target = room();
  fillBox(target.get(), { 0.1, 0.1, 0.1 }, { 0.3, 0.2, 0.2 }, true);
  const auto result = run(model.get(), target.get(), config());
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  EXPECT_EQ(result.clusters[0].cell_count, 2u);
  EXPECT_NEAR(result.clusters[0].volume_m3, 0.002, 1e-12);
}

TEST_P(OctreeMode, UnknownModelSpaceIsNoEvidenceForExceeding)
{
  auto model = freeSpace(kRes, { 0, 0, 0 }, { 1, 2, 2 });  // x >= 1 never observed
  auto target = room();
  fillBox(target.get(), { 1.2, 0.4, 0.4 }, { 1.6, 0.8, 0.8 }, true);
  const auto result = run(model.get(), target.get(), config());
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.clusters.empty());
}

TEST_P(OctreeMode, UnknownTargetSpaceIsNoEvidenceForMissing)
{
  auto model = room();
  fillBox(model.get(), { 1.2, 0.4, 0.4 }, { 1.6, 0.8, 0.8 }, true);
  auto target = freeSpace(kRes, { 0, 0, 0 }, { 1, 2, 2 });
  const auto result = run(model.get(), target.get(), config());
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.clusters.empty());
}

TEST_P(OctreeMode, PartlyKnownOverlapUsesOnlyTheKnownLeaves)
{
  // Target coarse 0.8 leaf; model knows only one 0.4 octant of it (free): ratio 0/1 -> exceeding.
  auto model = freeSpace(kRes, { 0, 0, 0 }, { 0.4, 0.4, 0.4 });
  auto target = std::make_unique<octomap::OcTree>(kRes);
  fillBox(target.get(), { 0, 0, 0 }, { 0.8, 0.8, 0.8 }, true);
  const auto result = run(model.get(), target.get(), config());
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  EXPECT_NEAR(result.clusters[0].volume_m3, 0.512, 1e-9);
}

TEST_P(OctreeMode, MissingRatioEdgeIsInclusive)
{
  // Model coarse occupied 0.8 leaf; target: 2 of the 8 octants occupied, the rest free -> 0.25.
  auto model = room(), target = room();
  fillBox(model.get(), { 0, 0, 0 }, { 0.8, 0.8, 0.8 }, true);
  fillBox(target.get(), { 0, 0, 0 }, { 0.8, 0.4, 0.4 }, true);
  auto c = config();
  c.missing_ratio = 0.25;
  auto result = run(model.get(), target.get(), c);
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  EXPECT_EQ(result.clusters[0].kind, scd::Kind::Missing);
  c.missing_ratio = 0.24;
  result = scd::detectOctreeChanges(*model, *target, c);
  EXPECT_TRUE(result.clusters.empty());
}

TEST_P(OctreeMode, VolumeFilterKeepsAClusterOfExactlyTheThresholdAndDropsSmaller)
{
  auto model = room(), target = room();
  fillBox(target.get(), { 0.4, 0.4, 0.4 }, { 0.7, 0.5, 0.5 }, true);
  auto c = config();
  const double volume = run(model.get(), target.get(), c).clusters.at(0).volume_m3;
  c.volume_threshold_m3 = volume;
  EXPECT_EQ(scd::detectOctreeChanges(*model, *target, c).clusters.size(), 1u);
  c.volume_threshold_m3 = std::nextafter(volume, 1.0);
  EXPECT_TRUE(scd::detectOctreeChanges(*model, *target, c).clusters.empty());
}

TEST_P(OctreeMode, EmptyTreesGiveNoClustersAndNoError)
{
  octomap::OcTree empty_model(kRes), empty_target(kRes);
  auto result = scd::detectOctreeChanges(empty_model, empty_target, config());
  EXPECT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.clusters.empty());
  auto target = room();
  fillBox(target.get(), { 0.4, 0.4, 0.4 }, { 0.8, 0.8, 0.8 }, true);
  finish(target.get());
  result = scd::detectOctreeChanges(empty_model, *target, config());
  EXPECT_TRUE(result.ok());
  EXPECT_TRUE(result.clusters.empty());
}

TEST_P(OctreeMode, DisjointTreesGiveNothing)
{
  auto model = freeSpace(kRes, { 0, 0, 0 }, { 1, 1, 1 });
  fillBox(model.get(), { 0.2, 0.2, 0.2 }, { 0.4, 0.4, 0.4 }, true);
  auto target = freeSpace(kRes, { 5, 5, 5 }, { 6, 6, 6 });
  fillBox(target.get(), { 5.2, 5.2, 5.2 }, { 5.4, 5.4, 5.4 }, true);
  const auto result = run(model.get(), target.get(), config());
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.clusters.empty());
}

TEST_P(OctreeMode, SearchableBoxCutsAClusterAtItsBoundary)
{
  auto model = room(), target = room();
  fillBox(target.get(), { 0.4, 0.4, 0.4 }, { 1.2, 0.8, 0.8 }, true);
  auto c = config();
  c.searchable = scd::SearchableBox{ "world", scd::BoundingBox::fromMinMax({ 0, 0, 0 }, { 0.8, 2, 2 }) };
  const auto result = run(model.get(), target.get(), c);
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  expectVec(result.clusters[0].min, { 0.4, 0.4, 0.4 });
  expectVec(result.clusters[0].max, { 0.8, 0.8, 0.8 });
  EXPECT_NEAR(result.clusters[0].volume_m3, 0.064, 1e-9);
}

TEST_P(OctreeMode, SearchableBoxNotOnTheGridCutsCoarseLeavesToFinestVoxels)
{
  auto model = room(), target = room();
  fillBox(target.get(), { 0, 0, 0 }, { 0.8, 0.8, 0.8 }, true);  // one 0.8 m leaf
  auto c = config();
  c.searchable = scd::SearchableBox{ "world", scd::BoundingBox::fromMinMax({ 0, 0, 0 }, { 0.33, 2, 2 }) };
  const auto result = run(model.get(), target.get(), c);
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 1u);
  // Voxels whose centre is inside x < 0.33: x in [0, 0.3).
  EXPECT_NEAR(result.clusters[0].max[0], 0.3, 1e-9);
  EXPECT_NEAR(result.clusters[0].volume_m3, 0.3 * 0.8 * 0.8, 1e-9);
}

TEST_P(OctreeMode, CornerTouchingCellsJoinAndAOneVoxelGapSplits)
{
  auto model = room(), target = room();
  fillBox(target.get(), { 0.2, 0.2, 0.2 }, { 0.4, 0.4, 0.4 }, true);
  fillBox(target.get(), { 0.4, 0.4, 0.4 }, { 0.5, 0.5, 0.5 }, true);  // touches at a corner
  fillBox(target.get(), { 0.6, 0.2, 0.2 }, { 0.7, 0.3, 0.3 }, true);  // one voxel away
  const auto result = run(model.get(), target.get(), config());
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 2u);
  EXPECT_NEAR(result.clusters[0].volume_m3, 0.009, 1e-9);
  EXPECT_NEAR(result.clusters[1].volume_m3, 0.001, 1e-9);
}

TEST_P(OctreeMode, ResolutionMismatchIsAClearError)
{
  octomap::OcTree model(0.1), target(0.05);
  const auto result = scd::detectOctreeChanges(model, target, config());
  EXPECT_FALSE(result.ok());
  EXPECT_NE(result.error.find("resolution mismatch"), std::string::npos) << result.error;
}

TEST_P(OctreeMode, InvalidConfigIsAnErrorNotAResult)
{
  octomap::OcTree model(kRes), target(kRes);
  auto c = config();
  c.exceeding_ratio = 1.5;
  EXPECT_NE(scd::detectOctreeChanges(model, target, c).error.find("exceeding_ratio"), std::string::npos);
  c = config();
  c.volume_threshold_m3 = std::nan("");
  EXPECT_FALSE(scd::detectOctreeChanges(model, target, c).ok());
  c = config();
  c.searchable = scd::SearchableBox{ "world", scd::BoundingBox::fromMinMax({ 1, 0, 0 }, { 0, 1, 1 }) };
  EXPECT_NE(scd::detectOctreeChanges(model, target, c).error.find("searchable"), std::string::npos);
}

TEST_P(OctreeMode, ClustersComeLargestFirstWithExceedingBeforeMissing)
{
  auto model = room(), target = room();
  fillBox(target.get(), { 0.2, 0.2, 0.2 }, { 0.3, 0.3, 0.3 }, true);
  fillBox(target.get(), { 1.2, 1.2, 1.2 }, { 1.5, 1.5, 1.5 }, true);
  fillBox(model.get(), { 0.2, 1.2, 0.2 }, { 0.9, 1.5, 0.5 }, true);
  const auto result = run(model.get(), target.get(), config());
  ASSERT_EQ(result.clusters.size(), 3u);
  EXPECT_EQ(result.clusters[0].kind, scd::Kind::Exceeding);
  EXPECT_GT(result.clusters[0].volume_m3, result.clusters[1].volume_m3);
  EXPECT_EQ(result.clusters[1].kind, scd::Kind::Exceeding);
  EXPECT_EQ(result.clusters[2].kind, scd::Kind::Missing);
}

INSTANTIATE_TEST_SUITE_P(BothAlgorithms, OctreeMode, ::testing::Values(scd::Algorithm::Fast, scd::Algorithm::Thesis),
                         [](const ::testing::TestParamInfo<scd::Algorithm>& info) { return scd::toString(info.param); });

namespace
{
/// Defaults (the object-sized filter on), this test's algorithm, a 2 cm grid.
scd::DetectionConfig objectFilterConfig(scd::Algorithm algorithm)
{
  scd::DetectionConfig c = scd::DetectionConfig::spec();
  c.algorithm = algorithm;
  c.volume_threshold_m3 = 0.0;
  c.min_extent_m = 0.05;
  c.min_width_m = 0.04;
  c.min_cells = 15;
  return c;
}
}  // namespace

TEST_P(OctreeMode, ObjectSizedFilterKeepsASmallCupThatTheSpecVolumeFilterDrops)
{
  // A 6 cm cup seen as a one-cell shell at 2 cm leaves: its front face and top (3x3 + 3x2
  // cells), 15 cells, 0.00012 m^3 of cells: SPEC's 0.001 m^3 asks for 125 of them.
  constexpr double res = 0.02;
  auto model = freeSpace(res, { 0, 0, 0 }, { 0.6, 0.6, 0.6 });
  auto target = freeSpace(res, { 0, 0, 0 }, { 0.6, 0.6, 0.6 });
  fillBox(target.get(), { 0.2, 0.2, 0.2 }, { 0.26, 0.22, 0.26 }, true);  // front face
  fillBox(target.get(), { 0.2, 0.22, 0.24 }, { 0.26, 0.26, 0.26 }, true);  // top
  finish(model.get());
  finish(target.get());
  auto spec = scd::DetectionConfig::spec();
  spec.algorithm = GetParam();
  EXPECT_TRUE(scd::detectOctreeChanges(*model, *target, spec).clusters.empty());
  const auto result = scd::detectOctreeChanges(*model, *target, objectFilterConfig(GetParam()));
  ASSERT_EQ(result.clusters.size(), 1u);
  EXPECT_EQ(result.clusters[0].cells.size(), 15u);
}

TEST_P(OctreeMode, ObjectSizedFilterDropsNoiseSpecksAndThinStrips)
{
  constexpr double res = 0.02;
  auto model = freeSpace(res, { 0, 0, 0 }, { 0.6, 0.6, 0.6 });
  auto target = freeSpace(res, { 0, 0, 0 }, { 0.6, 0.6, 0.6 });
  fillBox(target.get(), { 0.1, 0.1, 0.1 }, { 0.14, 0.14, 0.12 }, true);  // 4 cells: a speck
  fillBox(target.get(), { 0.1, 0.4, 0.1 }, { 0.12, 0.44, 0.12 }, true);  // 2 cells, 4 cm: too short
  fillBox(target.get(), { 0.3, 0.3, 0.3 }, { 0.34, 0.34, 0.38 }, true);  // 16 cells, 4-8 cm: kept
  fillBox(target.get(), { 0.4, 0.4, 0.4 }, { 0.48, 0.44, 0.42 }, true);  // 8 cells, 8 cm: too few
  finish(model.get());
  finish(target.get());
  const auto result = scd::detectOctreeChanges(*model, *target, objectFilterConfig(GetParam()));
  ASSERT_EQ(result.clusters.size(), 1u);
  EXPECT_NEAR(result.clusters[0].center[2], 0.34, 1e-6);
}

TEST_P(OctreeMode, ObjectSizedFilterDropsALineOneVoxelThickButKeepsAPatchTwoVoxelsWide)
{
  // The far table edge of a real capture came and went between captures as a 22 cm line of
  // single cells: long and with enough cells, but no object's surface.
  constexpr double res = 0.02;
  auto model = freeSpace(res, { 0, 0, 0 }, { 0.6, 0.6, 0.6 });
  auto target = freeSpace(res, { 0, 0, 0 }, { 0.6, 0.6, 0.6 });
  fillBox(target.get(), { 0.1, 0.1, 0.1 }, { 0.42, 0.12, 0.12 }, true);  // 16 cells in a row
  fillBox(target.get(), { 0.1, 0.4, 0.4 }, { 0.26, 0.44, 0.42 }, true);  // 8 x 2 cells
  finish(model.get());
  finish(target.get());
  const auto result = scd::detectOctreeChanges(*model, *target, objectFilterConfig(GetParam()));
  ASSERT_EQ(result.clusters.size(), 1u);
  EXPECT_NEAR(result.clusters[0].center[1], 0.42, 1e-6);
  auto no_width = objectFilterConfig(GetParam());
  no_width.min_width_m = 0.0;
  EXPECT_EQ(scd::detectOctreeChanges(*model, *target, no_width).clusters.size(), 2u);
}

TEST(DetectionConfigProfiles, FixedCameraIsTheDefaultsWithoutTolerance)
{
  scd::DetectionConfig c;
  c.algorithm = scd::Algorithm::Thesis;
  ASSERT_TRUE(scd::DetectionConfig::profile("fixed-camera", &c));
  EXPECT_EQ(c.tolerance_m, 0.0);
  EXPECT_EQ(c.algorithm, scd::Algorithm::Thesis);  // kept: not a detection parameter
  EXPECT_EQ(c.min_cells, scd::DetectionConfig().min_cells);
  ASSERT_TRUE(scd::DetectionConfig::profile("robot", &c));
  EXPECT_EQ(c.tolerance_m, scd::DetectionConfig().tolerance_m);
  EXPECT_FALSE(scd::DetectionConfig::profile("tabletop", &c));
}

TEST(DetectionConfigProfiles, NegativeMinimumsAreRefused)
{
  scd::DetectionConfig c;
  c.min_cells = -1;
  EXPECT_NE(c.validate().find("min_cells"), std::string::npos);
  c = scd::DetectionConfig();
  c.min_extent_m = -0.01;
  EXPECT_NE(c.validate().find("min_extent_m"), std::string::npos);
  c = scd::DetectionConfig();
  c.min_width_m = std::nan("");
  EXPECT_NE(c.validate().find("min_width_m"), std::string::npos);
}
