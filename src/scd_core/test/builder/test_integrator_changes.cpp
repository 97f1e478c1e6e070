// What the integrator reports as changed cells (checked against tree snapshots) and its runtime
// sensor-model update.
#include <map>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "scd_core/builder/fast_integrator.h"

using spatial_change_detection::builder::CellChange;
using spatial_change_detection::builder::FastIntegrator;
using spatial_change_detection::builder::IntegratorConfig;
using spatial_change_detection::builder::SensorModelConfig;

namespace
{
using KeyTuple = std::tuple<unsigned, unsigned, unsigned>;
enum class State
{
  kUnknown,
  kFree,
  kOccupied
};

KeyTuple tupleOf(const octomap::OcTreeKey& k)
{
  return KeyTuple(k[0], k[1], k[2]);
}

/** Every max-depth voxel's state (pruned leaves expanded). */
std::map<KeyTuple, State> states(const octomap::OcTree& tree)
{
  octomap::OcTree expanded(tree);
  expanded.expand();
  std::map<KeyTuple, State> out;
  for (auto it = expanded.begin_leafs(); it != expanded.end_leafs(); ++it)
    out[tupleOf(it.getKey())] = expanded.isNodeOccupied(*it) ? State::kOccupied : State::kFree;
  return out;
}

/** The changes an integration must report: voxels whose state differs between the two snapshots. */
std::map<KeyTuple, bool> expectedChanges(const std::map<KeyTuple, State>& before,
                                         const std::map<KeyTuple, State>& after)
{
  std::map<KeyTuple, bool> out;
  for (const auto& [key, state] : after)
  {
    const auto old = before.find(key);
    if (old == before.end() || old->second != state)
      out[key] = state == State::kOccupied;
  }
  return out;
}

octomap::Pointcloud wall(float x_m)
{
  octomap::Pointcloud pc;
  for (float y = -0.5f; y <= 0.5f; y += 0.01f)
    for (float z = -0.5f; z <= 0.5f; z += 0.01f)
      pc.push_back(x_m, y, z);
  return pc;
}

IntegratorConfig config(int threads)
{
  IntegratorConfig c;
  c.resolution_m = 0.05;
  c.num_threads = threads;
  return c;
}
}  // namespace

TEST(IntegratorChanges, ReportedCellsAreExactlyThoseWhoseStateChanged)
{
  for (int threads : { 1, 2 })
  {
    FastIntegrator integrator(config(threads));
    auto tree = integrator.makeTree();
    // A wall seen once, then a farther wall: the old wall's voxels turn free after a few scans.
    const float walls[] = { 1.0f, 1.5f, 1.5f, 1.5f, 1.5f };
    std::size_t flips_to_free = 0;
    std::vector<CellChange> changes;
    for (float x : walls)
    {
      const auto before = states(*tree);
      const auto stats = integrator.integrate(wall(x), octomap::point3d(0, 0.02f, -0.01f), *tree, &changes);
      const auto expected = expectedChanges(before, states(*tree));
      std::map<KeyTuple, bool> reported;
      for (const CellChange& c : changes)
        EXPECT_TRUE(reported.emplace(tupleOf(c.key), c.occupied).second) << "a voxel reported twice";
      EXPECT_EQ(reported, expected) << "threads " << threads << ", wall at " << x;
      if (before.empty())
        EXPECT_EQ(changes.size(), stats.occupied_updates + stats.free_updates) << "first scan: every update is new";
      for (const auto& [key, occupied] : reported)
        flips_to_free += !occupied && before.count(key) && before.at(key) == State::kOccupied;
    }
    EXPECT_GT(flips_to_free, 100u) << "the moved wall must show up as occupied -> free changes";
  }
}

TEST(IntegratorChanges, RepeatingAScanChangesNothingAndNullSkipsTracking)
{
  FastIntegrator integrator(config(2));
  auto tree = integrator.makeTree();
  std::vector<CellChange> changes;
  integrator.integrate(wall(1.2f), octomap::point3d(0, 0, 0), *tree, &changes);
  EXPECT_GT(changes.size(), 1000u);
  integrator.integrate(wall(1.2f), octomap::point3d(0, 0, 0), *tree, &changes);
  EXPECT_TRUE(changes.empty()) << changes.size() << " voxels reported for a repeated scan";
  auto untracked = integrator.makeTree();
  integrator.integrate(wall(1.2f), octomap::point3d(0, 0, 0), *untracked);
  integrator.integrate(wall(1.2f), octomap::point3d(0, 0, 0), *untracked);
  EXPECT_EQ(untracked->size(), tree->size());
}

TEST(IntegratorChanges, SetSensorModelValidatesAndKeepsTheOldModelOnError)
{
  FastIntegrator integrator(config(1));
  SensorModelConfig model = integrator.config().sensor_model;
  model.prob_hit = 0.9;
  model.max_range_m = 0.8;
  integrator.setSensorModel(model);
  EXPECT_DOUBLE_EQ(integrator.config().sensor_model.prob_hit, 0.9);
  auto tree = integrator.makeTree();
  EXPECT_NEAR(tree->getProbHit(), 0.9, 1e-6);
  integrator.integrate(wall(1.2f), octomap::point3d(0, 0, 0), *tree);
  EXPECT_EQ(tree->search(1.2, 0.0, 0.0), nullptr) << "the new max_range must cut the rays";

  SensorModelConfig bad = model;
  bad.clamp_min = 0.99;
  EXPECT_THROW(integrator.setSensorModel(bad), std::invalid_argument);
  EXPECT_DOUBLE_EQ(integrator.config().sensor_model.clamp_min, model.clamp_min);
  EXPECT_DOUBLE_EQ(integrator.config().sensor_model.max_range_m, 0.8);
}
