// Continuing a cluster over surface the other recording has no evidence for (unseen_growth_m):
// the builder leaves the band in front of every surface unknown, so a new object that reaches
// into that band of the model is cut there unless the cluster continues over it.
#include <gtest/gtest.h>

#include "scene.h"
#include "scd_core/compact_octree.h"
#include "scd_core/detection.h"

#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace scd = spatial_change_detection;

namespace
{
constexpr double kRes = 0.1;

/// A slab one voxel thick and three wide along x over [x0, x1) in otherwise free space [0, 2)^3.
std::unique_ptr<octomap::OcTree> slab(double x0, double x1)
{
  auto tree = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  scd_test::fillBox(tree.get(), { x0, 0.4, 0.4 }, { x1, 0.7, 0.5 }, true);
  scd_test::finish(tree.get());
  return tree;
}

/// Free space over x in [0, 2) except the unknown gap [gap0, gap1) (never observed).
std::unique_ptr<octomap::OcTree> freeWithGap(double gap0, double gap1)
{
  auto tree = scd_test::freeSpace(kRes, { 0, 0, 0 }, { gap0, 2, 2 });
  scd_test::fillBox(tree.get(), { gap1, 0, 0 }, { 2, 2, 2 }, false);
  scd_test::finish(tree.get());
  return tree;
}

scd::DetectionConfig config(double growth_m)
{
  scd::DetectionConfig c;
  c.tolerance_m = 0.0;
  c.exceeding_firm_free_min_fraction = 0.0;
  c.unseen_growth_m = growth_m;
  c.extent_growth_max_m = 0.0;  // bounds = cells, so they show what grew (test_extent_growth.cpp)
  return c;
}

std::vector<scd::Cluster> of(const scd::DetectionResult& r, scd::Kind kind)
{
  std::vector<scd::Cluster> out;
  for (const scd::Cluster& c : r.clusters)
    if (c.kind == kind)
      out.push_back(c);
  return out;
}
}  // namespace

TEST(ClusterGrowth, ExceedingClusterContinuesOverSurfaceTheModelNeverSaw)
{
  const auto model = freeWithGap(1.0, 2.0);  // x >= 1 unknown in the model
  const auto target = slab(0.5, 1.5);
  const double expected_max_x[] = { 1.0, 1.2, 1.5 };  // off, two voxels, past the slab's end
  const double growth_m[] = { 0.0, 0.2, 1.0 };
  for (int i = 0; i < 3; ++i)
  {
    const auto r = scd::detectOctreeChanges(*model, *target, config(growth_m[i]));
    ASSERT_TRUE(r.ok()) << r.error;
    const auto found = of(r, scd::Kind::Exceeding);
    ASSERT_EQ(found.size(), 1u) << "growth " << growth_m[i];
    EXPECT_NEAR(found[0].min[0], 0.5, 1e-6);
    EXPECT_NEAR(found[0].max[0], expected_max_x[i], 1e-6) << "growth " << growth_m[i];
    EXPECT_EQ(found[0].cell_count, static_cast<std::size_t>(std::lround((expected_max_x[i] - 0.5) / kRes) * 3));
  }
}

TEST(ClusterGrowth, DoesNotContinueOverSurfaceTheOtherTreeSawOccupied)
{
  // The model saw the slab's far half where it is now: unchanged surface, not part of the change.
  auto model = freeWithGap(1.0, 2.0);
  scd_test::fillBox(model.get(), { 1.0, 0.4, 0.4 }, { 1.5, 0.7, 0.5 }, true);
  scd_test::finish(model.get());
  const auto r = scd::detectOctreeChanges(*model, *slab(0.5, 1.5), config(1.0));
  ASSERT_TRUE(r.ok()) << r.error;
  const auto found = of(r, scd::Kind::Exceeding);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].max[0], 1.0, 1e-6);
}

TEST(ClusterGrowth, ClustersThatGrowTowardsEachOtherStaySeparate)
{
  // Two changes on either side of a gap the model never saw: each takes the cells it reaches first.
  const auto r = scd::detectOctreeChanges(*freeWithGap(0.8, 1.2), *slab(0.2, 1.8), config(1.0));
  ASSERT_TRUE(r.ok()) << r.error;
  const auto found = of(r, scd::Kind::Exceeding);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].cell_count + found[1].cell_count, 48u);  // 18 + 18 inconsistent, 12 grown
  EXPECT_EQ(found[0].cell_count, 24u);
  EXPECT_NEAR(std::min(found[0].max[0], found[1].max[0]), 1.0, 1e-6);
}

TEST(ClusterGrowth, MissingClusterContinuesOverSurfaceTheTargetNeverSaw)
{
  const auto r = scd::detectOctreeChanges(*slab(0.5, 1.5), *freeWithGap(1.0, 2.0), config(0.2));
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_TRUE(of(r, scd::Kind::Exceeding).empty());
  const auto found = of(r, scd::Kind::Missing);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].max[0], 1.2, 1e-6);
}

TEST(ClusterGrowth, StaysInsideTheSearchableBox)
{
  scd::DetectionConfig c = config(1.0);
  c.searchable = scd::SearchableBox{ "world", scd::BoundingBox::fromMinMax({ { 0, 0, 0 } }, { { 1.1, 2, 2 } }) };
  const auto r = scd::detectOctreeChanges(*freeWithGap(1.0, 2.0), *slab(0.5, 1.5), c);
  ASSERT_TRUE(r.ok()) << r.error;
  const auto found = of(r, scd::Kind::Exceeding);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].max[0], 1.1, 1e-6);
}

TEST(ClusterGrowth, ClustersBelowTheFiltersDoNotGrowIntoOnes)
{
  // 3 inconsistent cells (below min_cells 10) next to a long unseen stretch: still nothing.
  const auto r = scd::detectOctreeChanges(*freeWithGap(0.6, 2.0), *slab(0.5, 1.5), config(1.0));
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_TRUE(of(r, scd::Kind::Exceeding).empty());
}

TEST(ClusterGrowth, CompactTreesGiveTheSameClusters)
{
  const auto model = freeWithGap(1.0, 2.0);
  const auto target = slab(0.5, 1.5);
  const auto full = scd::detectOctreeChanges(*model, *target, config(0.2));
  const auto compact =
      scd::detectOctreeChanges(scd::CompactOcTree(*model), scd::CompactOcTree(*target), config(0.2));
  ASSERT_TRUE(full.ok() && compact.ok()) << full.error << compact.error;
  ASSERT_EQ(full.clusters.size(), compact.clusters.size());
  for (std::size_t i = 0; i < full.clusters.size(); ++i)
  {
    EXPECT_EQ(full.clusters[i].cell_count, compact.clusters[i].cell_count);
    EXPECT_EQ(full.clusters[i].max, compact.clusters[i].max);
  }
}

TEST(ClusterGrowth, OnlyTheFixedCameraProfileGrowsAndValidateRejectsBadValues)
{
  EXPECT_EQ(scd::DetectionConfig::spec().unseen_growth_m, 0.0);
  scd::DetectionConfig profile;
  ASSERT_TRUE(scd::DetectionConfig::profile("fixed-camera", &profile));
  EXPECT_EQ(profile.unseen_growth_m, 0.05);
  ASSERT_TRUE(scd::DetectionConfig::profile("robot", &profile));
  EXPECT_EQ(profile.unseen_growth_m, 0.0);
  scd::DetectionConfig c;
  c.unseen_growth_m = -0.01;
  EXPECT_NE(c.validate().find("unseen_growth_m"), std::string::npos);
  c.unseen_growth_m = std::nan("");
  EXPECT_NE(c.validate().find("unseen_growth_m"), std::string::npos);
}
