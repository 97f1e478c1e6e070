// Property test: `fast` and `thesis` report identical clusters on randomized trees (fixed seeds).
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene.h"
#include "scd_core/detection.h"

namespace scd = spatial_change_detection;

namespace
{
constexpr double kRes = 0.1;
constexpr int kVoxels = 24;  // domain edge [voxels]

std::unique_ptr<octomap::OcTree> randomTree(unsigned seed, unsigned variant, bool weak_voxels)
{
  std::mt19937 base(seed);
  auto tree = std::make_unique<octomap::OcTree>(kRes);
  scd_test::addRandomBlocks(&base, tree.get(), kVoxels, 60, 0.2);  // shared layout, partly unknown
  std::mt19937 change(seed * 7919u + variant);
  scd_test::addRandomBlocks(&change, tree.get(), kVoxels, 15, 0.5);  // what differs between model and target
  if (weak_voxels)
    scd_test::addWeakVoxels(&change, tree.get(), kVoxels, 150);
  scd_test::finish(tree.get());
  return tree;
}

/// SPEC §3 semantics with random ratios, volume threshold and searchable box; with `extensions`
/// also a random tolerance (0 to 2 voxels, not always a voxel multiple) and probability margins.
scd::DetectionConfig randomConfig(std::mt19937* rng, bool extensions)
{
  const double ratios[] = { 0.0, 0.1, 0.25, 0.5, 1.0 };
  std::uniform_int_distribution<int> pick(0, 4);
  scd::DetectionConfig config = scd::DetectionConfig::spec();
  if (extensions)
  {
    const double tolerances[] = { 0.0, 0.05, 0.1, 0.15, 0.2 };
    config.tolerance_m = tolerances[pick(*rng)];
    config.free_max_probability = std::bernoulli_distribution(0.5)(*rng) ? 0.35 : 1.0;
    config.occupied_min_probability = std::bernoulli_distribution(0.5)(*rng) ? 0.65 : 0.0;
    // Shared pre/post steps: both algorithms must still agree with them on.
    config.registration_max_shift_m = std::bernoulli_distribution(0.5)(*rng) ? 0.3 : 0.0;
    config.extent_center = std::bernoulli_distribution(0.5)(*rng);
  }
  config.exceeding_ratio = ratios[pick(*rng)];
  config.missing_ratio = ratios[pick(*rng)];
  config.volume_threshold_m3 = std::bernoulli_distribution(0.5)(*rng) ? 0.0 : 0.003;
  if (std::bernoulli_distribution(0.5)(*rng))
  {
    std::uniform_real_distribution<double> corner(0.0, kVoxels * kRes);
    const double a = corner(*rng), b = corner(*rng);
    config.searchable = scd::SearchableBox{ "world", scd::BoundingBox::fromMinMax({ 0.1, std::min(a, b), -1 },
                                                                                  { 2.05, std::max(a, b) + 0.1, 9 }) };
  }
  return config;
}

std::vector<scd::Region> randomRegions(std::mt19937* rng)
{
  std::uniform_real_distribution<double> coord(0.0, kVoxels * kRes), extent(0.05, 1.0);
  std::vector<scd::Region> regions;
  for (int i = 0; i < 12; ++i)
  {
    const auto state = std::bernoulli_distribution(0.5)(*rng) ? scd::BoxState::Free : scd::BoxState::Occupied;
    regions.push_back({ "r" + std::to_string(i), "",
                        scd::BoundingBox({ coord(*rng), coord(*rng), coord(*rng) },
                                         { extent(*rng), extent(*rng), extent(*rng) }, state) });
  }
  return regions;
}

void expectSameClusters(const scd::DetectionResult& fast, const scd::DetectionResult& thesis, unsigned seed)
{
  ASSERT_TRUE(fast.ok()) << fast.error;
  ASSERT_TRUE(thesis.ok()) << thesis.error;
  ASSERT_EQ(fast.clusters.size(), thesis.clusters.size()) << "seed " << seed;
  for (std::size_t i = 0; i < fast.clusters.size(); ++i)
  {
    const scd::Cluster &a = fast.clusters[i], &b = thesis.clusters[i];
    EXPECT_EQ(a.kind, b.kind) << "seed " << seed << " cluster " << i;
    EXPECT_EQ(a.cells, b.cells) << "seed " << seed << " cluster " << i;
    EXPECT_EQ(a.volume_m3, b.volume_m3) << "seed " << seed;
    EXPECT_EQ(a.center, b.center) << "seed " << seed;
    EXPECT_EQ(a.min, b.min) << "seed " << seed;
    EXPECT_EQ(a.max, b.max) << "seed " << seed;
    EXPECT_EQ(a.cell_count, b.cell_count) << "seed " << seed;
    EXPECT_EQ(a.region_id, b.region_id) << "seed " << seed;
  }
}
}  // namespace

class FastVsThesis : public ::testing::TestWithParam<bool>
{
};

TEST_P(FastVsThesis, OctreeModeGivesIdenticalClustersOnRandomTrees)
{
  const bool extensions = GetParam();
  std::size_t total_clusters = 0;
  for (unsigned seed = 1; seed <= 60; ++seed)
  {
    const auto model = randomTree(seed, 1, extensions), target = randomTree(seed, 2, extensions);
    std::mt19937 rng(seed);
    scd::DetectionConfig config = randomConfig(&rng, extensions);
    config.algorithm = scd::Algorithm::Fast;
    const auto fast = scd::detectOctreeChanges(*model, *target, config);
    config.algorithm = scd::Algorithm::Thesis;
    const auto thesis = scd::detectOctreeChanges(*model, *target, config);
    expectSameClusters(fast, thesis, seed);
    total_clusters += fast.clusters.size();
  }
  EXPECT_GT(total_clusters, 60u);  // the trees really differ: the comparison is not vacuous
}

TEST_P(FastVsThesis, OctreeModeGivesIdenticalClustersOnAnyNumberOfThreads)
{
  const bool extensions = GetParam();
  for (unsigned seed = 200; seed < 230; ++seed)
  {
    const auto model = randomTree(seed, 1, extensions), target = randomTree(seed, 2, extensions);
    std::mt19937 rng(seed);
    scd::DetectionConfig config = randomConfig(&rng, extensions);
    config.algorithm = scd::Algorithm::Fast;
    config.num_threads = 1;
    const auto one = scd::detectOctreeChanges(*model, *target, config);
    for (int threads : { 2, 3, 8 })
    {
      config.num_threads = threads;
      expectSameClusters(scd::detectOctreeChanges(*model, *target, config), one, seed);
    }
  }
}

TEST_P(FastVsThesis, RegionsModeGivesIdenticalClustersOnRandomTrees)
{
  const bool extensions = GetParam();
  std::size_t total_clusters = 0;
  for (unsigned seed = 100; seed < 160; ++seed)
  {
    const auto target = randomTree(seed, 3, extensions);
    std::mt19937 rng(seed);
    scd::DetectionConfig config = randomConfig(&rng, extensions);
    const auto regions = randomRegions(&rng);
    config.algorithm = scd::Algorithm::Fast;
    const auto fast = scd::detectRegionChanges(regions, *target, config);
    config.algorithm = scd::Algorithm::Thesis;
    const auto thesis = scd::detectRegionChanges(regions, *target, config);
    expectSameClusters(fast, thesis, seed);
    total_clusters += fast.clusters.size();
  }
  EXPECT_GT(total_clusters, 60u);
}

// The tolerance must really change results on these trees, or the test above proves little.
TEST(FastVsThesisExtensions, TheRandomExtensionsChangeTheResults)
{
  std::size_t differing = 0;
  for (unsigned seed = 1; seed <= 20; ++seed)
  {
    const auto model = randomTree(seed, 1, true), target = randomTree(seed, 2, true);
    scd::DetectionConfig config = scd::DetectionConfig::spec();
    config.volume_threshold_m3 = 0.0;
    const std::size_t plain = scd::detectOctreeChanges(*model, *target, config).clusters.size();
    config.tolerance_m = 0.1;
    config.free_max_probability = 0.35;
    config.occupied_min_probability = 0.65;
    differing += scd::detectOctreeChanges(*model, *target, config).clusters.size() != plain ? 1 : 0;
  }
  EXPECT_GT(differing, 10u);
}

INSTANTIATE_TEST_SUITE_P(SpecAndExtensions, FastVsThesis, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? std::string("WithExtensions") : std::string("SpecExact");
                         });
