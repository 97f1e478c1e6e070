// ChangedBoundsTracker: every leaf that a scan adds, removes or changes (in the old tree or the
// new) lies inside the boxes it reports; growToLeaves grows to straddling leaves only.
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "scd_core/builder/changed_bounds.h"
#include "scd_core/builder/fast_integrator.h"

namespace sb = spatial_change_detection::builder;

namespace
{
using LeafId = std::tuple<unsigned, unsigned, unsigned, unsigned>;  // key of the lowest voxel, depth

std::map<LeafId, float> leaves(const octomap::OcTree& tree)
{
  std::map<LeafId, float> out;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it)
  {
    const unsigned size = 1u << (16 - it.getDepth());
    const octomap::OcTreeKey k = it.getIndexKey();
    out[LeafId(k[0] & ~(size - 1), k[1] & ~(size - 1), k[2] & ~(size - 1), it.getDepth())] = it->getLogOdds();
  }
  return out;
}

bool insideAny(const LeafId& leaf, const std::vector<sb::KeyBounds>& boxes)
{
  const unsigned size = 1u << (16 - std::get<3>(leaf));
  const unsigned first[3] = { std::get<0>(leaf), std::get<1>(leaf), std::get<2>(leaf) };
  for (const sb::KeyBounds& b : boxes)
  {
    bool inside = true;
    for (unsigned a = 0; a < 3; ++a)
      inside = inside && first[a] >= b.lo[a] && first[a] + size - 1 <= b.hi[a];
    if (inside)
      return true;
  }
  return false;
}

/// Leaves in one map and not (with the same value) in the other, either way.
std::vector<LeafId> differing(const std::map<LeafId, float>& a, const std::map<LeafId, float>& b)
{
  std::vector<LeafId> out;
  for (const auto& [id, value] : a)
  {
    const auto it = b.find(id);
    if (it == b.end() || it->second != value)
      out.push_back(id);
  }
  for (const auto& [id, value] : b)
    if (!a.count(id))
      out.push_back(id);
  return out;
}
}  // namespace

TEST(ChangedBounds, EveryChangedLeafIsInsideTheReportedBoxes)
{
  std::size_t changed_leaves = 0, coarse_changed = 0;
  for (unsigned seed = 1; seed <= 12; ++seed)
  {
    std::mt19937 rng(seed);
    sb::IntegratorConfig config;
    config.resolution_m = 0.05;
    if (seed % 2)
      config.crop = sb::AxisBox{ octomap::point3d(0.2f, -1.f, -1.f), octomap::point3d(1.5f, 1.f, 1.f) };
    if (seed % 3 == 0)
      config.sensor_model.max_range_m = 1.2;
    sb::FastIntegrator integrator(config);
    auto tree = integrator.makeTree();
    sb::ChangedBoundsTracker tracker(2);
    std::uniform_real_distribution<float> coord(-1.0f, 1.0f), depth(0.5f, 2.0f);
    for (int publication = 0; publication < 6; ++publication)
    {
      const auto before = leaves(*tree);
      for (int s = 0; s < 3; ++s)
      {
        const octomap::point3d origin(-0.3f, coord(rng) * 0.5f, coord(rng) * 0.5f);
        octomap::Pointcloud cloud;
        const float wall = depth(rng);
        for (int i = 0; i < 400; ++i)
          cloud.push_back(octomap::point3d(wall + 0.1f * coord(rng), coord(rng), coord(rng)));
        tracker.beforeScan(cloud, origin, integrator.config(), *tree);
        integrator.integrate(cloud, origin, *tree);
        tracker.afterScan(*tree);
      }
      bool all = true;
      const std::vector<sb::KeyBounds> boxes = tracker.take(&all);
      EXPECT_FALSE(all);
      EXPECT_LE(boxes.size(), 2u);
      for (const LeafId& leaf : differing(before, leaves(*tree)))
      {
        ++changed_leaves;
        coarse_changed += std::get<3>(leaf) < 16 ? 1 : 0;
        EXPECT_TRUE(insideAny(leaf, boxes)) << "seed " << seed << " depth " << std::get<3>(leaf);
      }
    }
  }
  EXPECT_GT(changed_leaves, 1000u);
  EXPECT_GT(coarse_changed, 100u);  // pruning and expansion happened: the growth is exercised
}

TEST(ChangedBounds, GrowsToStraddlingLeavesAndWholeBlocksOnly)
{
  octomap::OcTree tree(0.1);
  // One pruned 8x8x8 leaf (keys 32768..32775 on each axis) and a single voxel far off.
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 0; z < 8; ++z)
        tree.updateNode(octomap::OcTreeKey(32768 + x, 32768 + y, 32768 + z), true, false);
  tree.updateNode(octomap::OcTreeKey(32800, 32800, 32800), true, false);
  const sb::KeyBounds inner{ octomap::OcTreeKey(32770, 32770, 32770), octomap::OcTreeKey(32771, 32771, 32771) };
  const sb::KeyBounds grown = sb::growToLeaves(tree, inner);
  for (unsigned a = 0; a < 3; ++a)
  {
    EXPECT_EQ(grown.lo[a], 32768);
    EXPECT_EQ(grown.hi[a], 32775);
  }
  const sb::KeyBounds around{ octomap::OcTreeKey(32790, 32790, 32790), octomap::OcTreeKey(32810, 32810, 32810) };
  const sb::KeyBounds same = sb::growToLeaves(tree, around);  // only widened to 8-voxel blocks
  EXPECT_EQ(same.lo, octomap::OcTreeKey(32784, 32784, 32784));
  EXPECT_EQ(same.hi, octomap::OcTreeKey(32815, 32815, 32815));
}

TEST(ChangedBounds, MarkAllAndScansOutsideTheCropBox)
{
  sb::IntegratorConfig config;
  config.resolution_m = 0.1;
  config.crop = sb::AxisBox{ octomap::point3d(5.f, 5.f, 5.f), octomap::point3d(6.f, 6.f, 6.f) };
  sb::FastIntegrator integrator(config);
  auto tree = integrator.makeTree();
  sb::ChangedBoundsTracker tracker;
  octomap::Pointcloud cloud;
  cloud.push_back(octomap::point3d(1.f, 0.f, 0.f));
  tracker.beforeScan(cloud, octomap::point3d(0.f, 0.f, 0.f), integrator.config(), *tree);
  integrator.integrate(cloud, octomap::point3d(0.f, 0.f, 0.f), *tree);
  tracker.afterScan(*tree);
  bool all = true;
  EXPECT_TRUE(tracker.take(&all).empty());  // nothing the scan could touch is inside the crop box
  EXPECT_FALSE(all);
  tracker.markAll();
  tracker.take(&all);
  EXPECT_TRUE(all);
  tracker.take(&all);
  EXPECT_FALSE(all);  // take() starts over
}
