// Property test: incremental cycles (IncrementalDetector::update on the boxes ChangedBoundsTracker /
// growToLeaves give) report exactly the clusters of a full comparison, on random trees and random
// sequences of changes (fixed seeds); and smaller margins or boxes not grown to the leaves fail.
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "scene.h"
#include "scd_core/builder/changed_bounds.h"
#include "scd_core/builder/fast_integrator.h"
#include "scd_core/detection.h"
#include "scd_core/incremental_detection.h"

namespace scd = spatial_change_detection;
namespace sb = spatial_change_detection::builder;

namespace
{
constexpr double kRes = 0.1;
constexpr int kVoxels = 24;  // domain edge [voxels]

octomap::OcTreeKey keyAt(const octomap::OcTree& tree, int x, int y, int z)
{
  return tree.coordToKey((x + 0.5) * kRes, (y + 0.5) * kRes, (z + 0.5) * kRes);
}

/// Aligned blocks (so that many prune into coarse leaves) of clean or weak evidence.
void addBlocks(std::mt19937* rng, octomap::OcTree* tree, int count, double p_occupied)
{
  std::uniform_int_distribution<int> size_exp(0, 3);
  std::bernoulli_distribution occupied(p_occupied), weak(0.2);
  for (int i = 0; i < count; ++i)
  {
    const int size = 1 << size_exp(*rng);
    std::uniform_int_distribution<int> cell(0, kVoxels / size - 1);
    const int x0 = cell(*rng) * size, y0 = cell(*rng) * size, z0 = cell(*rng) * size;
    const bool occ = occupied(*rng);
    const float value = weak(*rng) ? (occ ? 0.5f : -0.6f) : (occ ? tree->getClampingThresMaxLog() : tree->getClampingThresMinLog());
    for (int x = x0; x < x0 + size; ++x)
      for (int y = y0; y < y0 + size; ++y)
        for (int z = z0; z < z0 + size; ++z)
          tree->setNodeValue(keyAt(*tree, x, y, z), value, true);
  }
}

std::unique_ptr<octomap::OcTree> randomTree(unsigned seed, unsigned variant)
{
  std::mt19937 base(seed);
  auto tree = std::make_unique<octomap::OcTree>(kRes);
  addBlocks(&base, tree.get(), 60, 0.2);
  std::mt19937 change(seed * 7919u + variant);
  addBlocks(&change, tree.get(), 15, 0.5);
  scd_test::finish(tree.get());
  return tree;
}

scd::DetectionConfig randomConfig(std::mt19937* rng)
{
  scd::DetectionConfig config = scd::DetectionConfig::spec();
  const double tolerances[] = { 0.0, 0.1, 0.15, 0.2 }, ratios[] = { 0.0, 0.25, 0.5 };
  config.tolerance_m = tolerances[std::uniform_int_distribution<int>(0, 3)(*rng)];
  config.exceeding_ratio = ratios[std::uniform_int_distribution<int>(0, 2)(*rng)];
  config.missing_ratio = ratios[std::uniform_int_distribution<int>(0, 2)(*rng)];
  config.free_max_probability = std::bernoulli_distribution(0.5)(*rng) ? 0.35 : 1.0;
  config.occupied_min_probability = std::bernoulli_distribution(0.5)(*rng) ? 0.65 : 0.0;
  config.extent_center = std::bernoulli_distribution(0.5)(*rng);
  config.volume_threshold_m3 = 0.0;
  config.min_cells = std::bernoulli_distribution(0.5)(*rng) ? 0 : 3;
  config.min_extent_m = 0.0;
  config.min_width_m = 0.0;
  if (std::bernoulli_distribution(0.3)(*rng))
    config.viewpoints_m = { { { -0.5, 1.2, 1.2 } } };
  if (std::bernoulli_distribution(0.5)(*rng))
    config.searchable = scd::SearchableBox{ "world", scd::BoundingBox::fromMinMax({ { 0.25, 0.1, 0.0 } },
                                                                                  { { 2.05, 2.2, 1.93 } }) };
  return config;
}

/// Hits or misses (octomap's own update, pruning as it goes) over a random small box; the box
/// they may have changed: the touched voxels, grown to the leaves straddling them before and after
/// (or not grown, to show that it is needed).
scd::BoundingBox randomChange(std::mt19937* rng, octomap::OcTree* tree, bool grow_to_leaves)
{
  std::uniform_int_distribution<int> corner(0, kVoxels - 1), edge(1, 6), updates(1, 4);
  const int x0 = corner(*rng), y0 = corner(*rng), z0 = corner(*rng);
  const int x1 = std::min(kVoxels - 1, x0 + edge(*rng) - 1), y1 = std::min(kVoxels - 1, y0 + edge(*rng) - 1),
            z1 = std::min(kVoxels - 1, z0 + edge(*rng) - 1);
  const sb::KeyBounds touched{ keyAt(*tree, x0, y0, z0), keyAt(*tree, x1, y1, z1) };
  sb::KeyBounds box = grow_to_leaves ? sb::growToLeaves(*tree, touched) : touched;
  std::bernoulli_distribution hit(0.5), sparse(0.3);
  const int repeat = updates(*rng);
  for (int x = x0; x <= x1; ++x)
    for (int y = y0; y <= y1; ++y)
      for (int z = z0; z <= z1; ++z)
      {
        if (sparse(*rng))
          continue;
        const bool occupied = hit(*rng);
        for (int r = 0; r < repeat; ++r)
          tree->updateNode(keyAt(*tree, x, y, z), occupied, false);
      }
  if (grow_to_leaves)
    box = sb::KeyBounds::unite(box, sb::growToLeaves(*tree, touched));
  const sb::AxisBox metres = toMetres(*tree, box);
  return scd::BoundingBox::fromMinMax({ { metres.min.x(), metres.min.y(), metres.min.z() } },
                                      { { metres.max.x(), metres.max.y(), metres.max.z() } });
}

bool sameClusters(const scd::DetectionResult& a, const scd::DetectionResult& b)
{
  if (!a.ok() || !b.ok() || a.clusters.size() != b.clusters.size())
    return false;
  for (std::size_t i = 0; i < a.clusters.size(); ++i)
  {
    const scd::Cluster &p = a.clusters[i], &q = b.clusters[i];
    if (p.kind != q.kind || p.cells != q.cells || p.volume_m3 != q.volume_m3 || p.center != q.center ||
        p.min != q.min || p.max != q.max || p.cell_count != q.cell_count)
      return false;
  }
  return true;
}

struct RunStats
{
  int steps = 0, mismatches = 0, changed_results = 0, incremental = 0;
};

/// seeds x steps of random changes, each followed by an incremental and a full comparison.
RunStats run(unsigned first_seed, unsigned seeds, int steps, const scd::IncrementalDetector::Margins& margins,
             bool grow_to_leaves)
{
  RunStats stats;
  for (unsigned seed = first_seed; seed < first_seed + seeds; ++seed)
  {
    const auto model = randomTree(seed, 1);
    auto target = randomTree(seed, 2);
    std::mt19937 rng(seed);
    const scd::DetectionConfig config = randomConfig(&rng);
    scd::IncrementalDetector detector(margins);
    scd::DetectionResult previous = detector.compareAll(*model, *target, config);
    EXPECT_TRUE(sameClusters(previous, scd::detectOctreeChanges(*model, *target, config))) << "seed " << seed;
    for (int step = 0; step < steps; ++step)
    {
      std::vector<scd::BoundingBox> boxes;
      const int changes = std::uniform_int_distribution<int>(1, 3)(rng);
      for (int c = 0; c < changes; ++c)
        boxes.push_back(randomChange(&rng, target.get(), grow_to_leaves));
      bool incremental = false;
      const scd::DetectionResult fast = detector.update(*model, *target, config, boxes, &incremental);
      const scd::DetectionResult full = scd::detectOctreeChanges(*model, *target, config);
      ++stats.steps;
      stats.incremental += incremental ? 1 : 0;
      stats.mismatches += sameClusters(fast, full) ? 0 : 1;
      stats.changed_results += sameClusters(full, previous) ? 0 : 1;
      previous = full;
    }
  }
  return stats;
}
}  // namespace

TEST(IncrementalDetection, EqualsTheFullComparisonOnRandomChangeSequences)
{
  const RunStats stats = run(1, 60, 8, {}, true);
  EXPECT_EQ(stats.mismatches, 0);
  EXPECT_EQ(stats.incremental, stats.steps);
  // The changes really move the results, so equality says something.
  EXPECT_GT(stats.changed_results, stats.steps / 3);
}

TEST(IncrementalDetection, AMissingMarginSmallerThanTheToleranceRingIsCaught)
{
  scd::IncrementalDetector::Margins margins;
  margins.missing_voxels = 0;
  EXPECT_GT(run(1, 60, 8, margins, true).mismatches, 0);
}

TEST(IncrementalDetection, BoxesNotGrownToTheLeavesAreCaught)
{
  EXPECT_GT(run(1, 60, 8, {}, false).mismatches, 0);
}

TEST(IncrementalDetection, FallsBackToAFullComparisonWhenItCannotBeIncremental)
{
  const auto model = randomTree(3, 1), other_model = randomTree(4, 1), target = randomTree(3, 2);
  scd::DetectionConfig config = scd::DetectionConfig::spec();
  scd::IncrementalDetector detector;
  bool incremental = true;
  EXPECT_TRUE(sameClusters(detector.update(*model, *target, config, {}, &incremental),
                           scd::detectOctreeChanges(*model, *target, config)));
  EXPECT_FALSE(incremental);  // nothing compared before
  detector.update(*model, *target, config, {}, &incremental);
  EXPECT_TRUE(incremental);
  EXPECT_TRUE(sameClusters(detector.update(*other_model, *target, config, {}, &incremental),
                           scd::detectOctreeChanges(*other_model, *target, config)));
  EXPECT_FALSE(incremental);  // another model
  config.registration_max_shift_m = 0.2;
  detector.update(*other_model, *target, config, {}, &incremental);
  EXPECT_FALSE(incremental);
  auto coarse = std::make_unique<octomap::OcTree>(2 * kRes);
  config.registration_max_shift_m = 0.0;
  detector.compareAll(*other_model, *target, config);
  EXPECT_FALSE(detector.update(*other_model, *coarse, config, {}, &incremental).ok());
}

// The builder's path: scans integrated by FastIntegrator, boxes from ChangedBoundsTracker.
TEST(IncrementalDetection, EqualsTheFullComparisonOnIntegratedScans)
{
  int mismatches = 0, changed = 0, steps = 0;
  for (unsigned seed = 1; seed <= 12; ++seed)
  {
    const auto model = randomTree(seed, 1);
    std::mt19937 rng(seed);
    sb::IntegratorConfig integrator_config;
    integrator_config.resolution_m = kRes;
    if (seed % 2)
      integrator_config.crop = sb::AxisBox{ octomap::point3d(0.3f, 0.f, 0.f), octomap::point3d(2.0f, 2.4f, 2.0f) };
    if (seed % 3 == 0)
      integrator_config.sensor_model.max_range_m = 1.5;
    sb::FastIntegrator integrator(integrator_config);
    auto target = integrator.makeTree();
    sb::ChangedBoundsTracker tracker(3);
    std::uniform_real_distribution<float> coord(0.0f, float(kVoxels * kRes)), side(-0.4f, 0.0f);
    const auto scan = [&](int points) {
      const octomap::point3d origin(side(rng), coord(rng), coord(rng));
      const octomap::point3d centre(coord(rng), coord(rng), coord(rng));
      octomap::Pointcloud cloud;
      std::normal_distribution<float> spread(0.0f, 0.15f);
      for (int i = 0; i < points; ++i)
        cloud.push_back(centre + octomap::point3d(spread(rng), spread(rng), spread(rng)));
      tracker.beforeScan(cloud, origin, integrator.config(), *target);
      integrator.integrate(cloud, origin, *target);
      tracker.afterScan(*target);
    };
    for (int i = 0; i < 10; ++i)
      scan(300);
    scd::DetectionConfig config = randomConfig(&rng);
    config.viewpoints_m.clear();
    bool all = false;
    tracker.take(&all);
    scd::IncrementalDetector detector;
    scd::DetectionResult previous = detector.compareAll(*model, *target, config);
    for (int step = 0; step < 6; ++step)
    {
      for (int i = 0, n = std::uniform_int_distribution<int>(1, 5)(rng); i < n; ++i)
        scan(100);  // several scans per publication, merged into at most 3 boxes
      std::vector<scd::BoundingBox> boxes;
      for (const sb::KeyBounds& box : tracker.take(&all))
      {
        const sb::AxisBox m = toMetres(*target, box);
        boxes.push_back(scd::BoundingBox::fromMinMax({ { m.min.x(), m.min.y(), m.min.z() } },
                                                     { { m.max.x(), m.max.y(), m.max.z() } }));
      }
      EXPECT_FALSE(all);
      EXPECT_LE(boxes.size(), 3u);
      const scd::DetectionResult fast = detector.update(*model, *target, config, boxes);
      const scd::DetectionResult full = scd::detectOctreeChanges(*model, *target, config);
      ++steps;
      mismatches += sameClusters(fast, full) ? 0 : 1;
      changed += sameClusters(full, previous) ? 0 : 1;
      previous = full;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(changed, steps / 3);
}
