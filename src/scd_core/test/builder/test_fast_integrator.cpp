// Behaviour of the fast integrator: geometry (plane -> occupied/free), NaN, max range, crop, and
// equality with liboctomap's insertPointCloud.
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scd_core/builder/fast_integrator.h"

using spatial_change_detection::builder::AxisBox;
using spatial_change_detection::builder::FastIntegrator;
using spatial_change_detection::builder::IntegrationStats;
using spatial_change_detection::builder::IntegratorConfig;

namespace
{
/** A wall x = x_m, y and z in [-half, half], points every step_m. */
octomap::Pointcloud wall(float x_m, float half = 0.5f, float step_m = 0.005f)
{
  octomap::Pointcloud pc;
  for (float y = -half; y <= half; y += step_m)
    for (float z = -half; z <= half; z += step_m)
      pc.push_back(x_m, y, z);
  return pc;
}

/** Two walls, a floor and a few scattered points: rays of many directions and lengths. */
octomap::Pointcloud scene()
{
  octomap::Pointcloud pc = wall(1.5f, 0.6f, 0.011f);
  for (float x = 0.3f; x < 1.5f; x += 0.013f)
    for (float y = -0.6f; y < 0.6f; y += 0.017f)
      pc.push_back(x, y, -0.45f);
  for (float y = -0.3f; y < 0.3f; y += 0.007f)
    for (float z = -0.2f; z < 0.3f; z += 0.009f)
      pc.push_back(0.9f + 0.2f * y, y, z);
  pc.push_back(0.4f, 0.33f, 0.21f);
  pc.push_back(-0.7f, 0.2f, 0.1f);
  return pc;
}

std::string serialise(const octomap::OcTree& tree)
{
  std::stringstream s;
  tree.writeData(s);
  return s.str();
}

/** Number of max-depth voxels whose log-odds differ (or that exist in one tree only). */
std::size_t countDifferences(const octomap::OcTree& a, const octomap::OcTree& b)
{
  octomap::OcTree ea(a), eb(b);
  ea.expand();
  eb.expand();
  std::size_t n = 0;
  for (auto it = ea.begin_leafs(); it != ea.end_leafs(); ++it)
  {
    octomap::OcTreeNode* o = eb.search(it.getKey());
    n += !o || o->getLogOdds() != it->getLogOdds();
  }
  for (auto it = eb.begin_leafs(); it != eb.end_leafs(); ++it)
    n += ea.search(it.getKey()) == nullptr;
  return n;
}

/** Identical trees serialise identically (structure, pruning and every log-odds value). */
::testing::AssertionResult sameTree(const octomap::OcTree& a, const octomap::OcTree& b)
{
  if (serialise(a) == serialise(b))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << countDifferences(a, b) << " voxels differ (" << a.size() << " vs "
                                       << b.size() << " nodes)";
}

octomap::OcTreeNode* nodeAt(octomap::OcTree& tree, double x, double y, double z)
{
  return tree.search(x, y, z);
}

bool occupiedAt(octomap::OcTree& tree, double x, double y, double z)
{
  octomap::OcTreeNode* n = nodeAt(tree, x, y, z);
  return n && tree.isNodeOccupied(n);
}

bool freeAt(octomap::OcTree& tree, double x, double y, double z)
{
  octomap::OcTreeNode* n = nodeAt(tree, x, y, z);
  return n && !tree.isNodeOccupied(n);
}

IntegratorConfig config(double resolution_m, int threads = 2)
{
  IntegratorConfig c;
  c.resolution_m = resolution_m;
  c.num_threads = threads;
  return c;
}

/** Integrates the scene from a few origins, with both ours and liboctomap's (discretize on/off). */
struct Comparison
{
  std::unique_ptr<octomap::OcTree> ours, discrete, plain;
  explicit Comparison(const IntegratorConfig& c, int repeats = 1)
  {
    FastIntegrator integrator(c);
    ours = integrator.makeTree();
    discrete = integrator.makeTree();
    plain = integrator.makeTree();
    const octomap::point3d origins[] = { { 0.f, 0.f, 0.f }, { 0.05f, -0.21f, 0.13f }, { -0.3f, 0.4f, 0.02f } };
    const octomap::Pointcloud pc = scene();
    for (int r = 0; r < repeats; ++r)
      for (const octomap::point3d& o : origins)
      {
        integrator.integrate(pc, o, *ours);
        discrete->insertPointCloud(pc, o, c.sensor_model.max_range_m, false, true);
        plain->insertPointCloud(pc, o, c.sensor_model.max_range_m, false, false);
      }
  }
};
}  // namespace

TEST(FastIntegrator, PlaneGivesOccupiedVoxelsOnItAndFreeVoxelsInFront)
{
  FastIntegrator integrator(config(0.05));
  auto tree = integrator.makeTree();
  const IntegrationStats s = integrator.integrate(wall(2.0f), octomap::point3d(0, 0, 0), *tree);
  EXPECT_TRUE(occupiedAt(*tree, 2.0, 0.0, 0.0));
  EXPECT_TRUE(occupiedAt(*tree, 2.0, 0.4, -0.4));
  EXPECT_TRUE(freeAt(*tree, 1.0, 0.0, 0.0));
  EXPECT_TRUE(freeAt(*tree, 0.1, 0.0, 0.0));
  EXPECT_TRUE(freeAt(*tree, 1.9, 0.3, 0.3));
  EXPECT_EQ(nodeAt(*tree, 2.2, 0.0, 0.0), nullptr) << "behind the wall must stay unknown";
  EXPECT_EQ(nodeAt(*tree, 1.0, 1.0, 0.0), nullptr) << "outside the view must stay unknown";
  EXPECT_LT(s.unique_endpoints, s.input_points / 10) << "endpoints were not deduplicated";
}

TEST(FastIntegrator, NonFinitePointsAreSkippedAndChangeNothing)
{
  FastIntegrator integrator(config(0.05));
  octomap::Pointcloud clean = wall(1.0f, 0.2f, 0.01f), dirty = clean;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  dirty.push_back(nan, 0.f, 0.f);
  dirty.push_back(0.5f, nan, nan);
  dirty.push_back(inf, 0.f, 0.f);
  dirty.push_back(0.f, -inf, 1.f);
  auto a = integrator.makeTree(), b = integrator.makeTree();
  integrator.integrate(clean, octomap::point3d(0, 0, 0), *a);
  const IntegrationStats s = integrator.integrate(dirty, octomap::point3d(0, 0, 0), *b);
  EXPECT_EQ(s.skipped_points, 4u);
  EXPECT_TRUE(sameTree(*a, *b));
}

TEST(FastIntegrator, MaxRangeCutsRaysAndDropsFarEndpoints)
{
  IntegratorConfig c = config(0.05);
  c.sensor_model.max_range_m = 1.5;
  FastIntegrator integrator(c);
  auto tree = integrator.makeTree();
  integrator.integrate(wall(3.0f), octomap::point3d(0, 0, 0), *tree);
  EXPECT_FALSE(occupiedAt(*tree, 3.0, 0.0, 0.0));
  EXPECT_EQ(nodeAt(*tree, 3.0, 0.0, 0.0), nullptr);
  EXPECT_TRUE(freeAt(*tree, 1.0, 0.0, 0.0));
  EXPECT_TRUE(freeAt(*tree, 1.4, 0.0, 0.0));
  EXPECT_EQ(nodeAt(*tree, 1.6, 0.0, 0.0), nullptr) << "free space must end at max_range";
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it)
    ASSERT_LE(it.getCoordinate().norm(), 1.5 + 0.05 * std::sqrt(3.0)) << "a voxel beyond max_range was updated";
}

TEST(FastIntegrator, CropBoxLimitsEveryUpdateButRaysFromOutsideStillClear)
{
  IntegratorConfig c = config(0.05);
  AxisBox box;
  box.min = octomap::point3d(0.8f, -0.3f, -0.3f);
  box.max = octomap::point3d(2.5f, 0.3f, 0.3f);
  c.crop = box;
  FastIntegrator integrator(c);
  auto tree = integrator.makeTree();
  integrator.integrate(wall(2.0f), octomap::point3d(0, 0, 0), *tree);  // camera outside the box
  EXPECT_TRUE(occupiedAt(*tree, 2.0, 0.0, 0.0));
  EXPECT_TRUE(freeAt(*tree, 1.0, 0.0, 0.0));
  EXPECT_EQ(nodeAt(*tree, 0.5, 0.0, 0.0), nullptr) << "free space before the box";
  EXPECT_EQ(nodeAt(*tree, 2.0, 0.45, 0.0), nullptr) << "wall outside the box";
  // Voxels containing the box corners belong to the box: allow one voxel of slack.
  const double slack = c.resolution_m + 1e-6;
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it)
  {
    const octomap::point3d p = it.getCoordinate();
    const double half = 0.5 * it.getSize();
    for (unsigned i = 0; i < 3; ++i)
    {
      ASSERT_GE(p(i) - half, box.min(i) - slack) << "leaf outside the crop box";
      ASSERT_LE(p(i) + half, box.max(i) + slack) << "leaf outside the crop box";
    }
  }
}

TEST(FastIntegrator, CroppedTreeEqualsFullTreeInsideTheBox)
{
  IntegratorConfig full = config(0.04), cropped = full;
  AxisBox box;
  box.min = octomap::point3d(0.5f, -0.4f, -0.5f);
  box.max = octomap::point3d(1.6f, 0.25f, 0.2f);
  cropped.crop = box;
  Comparison a(full), b(cropped);
  std::size_t compared = 0, differ = 0;
  for (auto it = b.ours->begin_leafs_bbx(box.min, box.max); it != b.ours->end_leafs_bbx(); ++it, ++compared)
  {
    octomap::OcTreeNode* n = a.ours->search(it.getKey());
    differ += !n || n->getLogOdds() != it->getLogOdds();
  }
  EXPECT_GT(compared, 1000u);
  // Rays entering the box start their traversal at the box face: voxel-corner ties may differ.
  EXPECT_LE(differ, compared / 1000) << differ << " of " << compared << " voxels differ";
}

TEST(FastIntegrator, EqualsInsertPointCloudWithDiscretizeAfterRepeatedScans)
{
  for (int threads : { 1, 2 })
  {
    Comparison c(config(0.05, threads), 4);  // 12 scans: saturation, pruning and expansion happen
    EXPECT_EQ(c.ours->size(), c.discrete->size()) << threads << " thread(s)";
    EXPECT_TRUE(sameTree(*c.ours, *c.discrete)) << threads << " thread(s)";
  }
}

TEST(FastIntegrator, EqualsInsertPointCloudWithDiscretizeWithMaxRange)
{
  IntegratorConfig cfg = config(0.03);
  cfg.sensor_model.max_range_m = 1.2;  // cuts the far wall's rays: endpoints near and far from the cube
  Comparison c(cfg);
  EXPECT_TRUE(sameTree(*c.ours, *c.discrete));
}

TEST(FastIntegrator, BigCloudOnTwoThreadsEqualsInsertPointCloudWithDiscretize)
{
  // A camera-sized cloud: many chunks of rays on two threads, NaN and far points at its end.
  octomap::Pointcloud pc = wall(1.5f, 0.6f, 0.004f);
  pc.push_back(wall(3.f, 0.6f, 0.02f));  // far beyond 1.52 m
  const octomap::Pointcloud lib_input = pc;
  pc.push_back(std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f);  // skipped
  ASSERT_GT(pc.size(), 60000u);
  for (double max_range_m : { -1., 1.52 })  // 1.52 m: cuts the far wall's rays and the near one's corners
  {
    IntegratorConfig cfg = config(0.05, 2);
    cfg.sensor_model.max_range_m = max_range_m;
    FastIntegrator integrator(cfg);
    auto ours = integrator.makeTree(), discrete = integrator.makeTree();
    const octomap::point3d origin(0.02f, -0.1f, 0.05f);
    const IntegrationStats s = integrator.integrate(pc, origin, *ours);
    discrete->insertPointCloud(lib_input, origin, max_range_m, false, true);
    EXPECT_EQ(s.skipped_points, 1u);
    EXPECT_TRUE(sameTree(*ours, *discrete)) << "max_range " << max_range_m;
  }
}

TEST(FastIntegrator, EqualsInsertPointCloudWithDiscretizeAtTheEndsOfKeySpace)
{
  // The mark grid is read out in bricks of 8^3 keys, aligned in key space: scans against the
  // lowest and highest keys (partial bricks, a grid that would reach past key 0xffff) and across
  // a key-space half (every Morton bit differs) must lose no voxel.
  const double resolution_m = 0.05;
  const double edge_m = 32768 * resolution_m;
  for (const octomap::point3d shift : { octomap::point3d(float(edge_m - 1.7), float(edge_m - 0.7), float(edge_m - 0.6)),
                                        // 0.5 m further in: next to the lowest keys liboctomap's own tree goes wrong
                                        octomap::point3d(float(1.3 - edge_m), float(1.2 - edge_m), float(1.1 - edge_m)),
                                        octomap::point3d(0.f, 0.f, 0.f) })
  {
    octomap::Pointcloud pc = scene();
    pc.transform(octomath::Pose6D(shift, octomath::Quaternion()));
    IntegratorConfig cfg = config(resolution_m, 2);
    FastIntegrator integrator(cfg);
    auto ours = integrator.makeTree(), discrete = integrator.makeTree();
    const octomap::point3d origin = shift + octomap::point3d(0.02f, -0.1f, 0.05f);
    integrator.integrate(pc, origin, *ours);
    discrete->insertPointCloud(pc, origin, -1., false, true);
    EXPECT_GT(ours->size(), 1000u) << "shift " << shift;
    EXPECT_TRUE(sameTree(*ours, *discrete)) << "shift " << shift;
  }
}

/** The six faces of a cube of edge 2 * half_m around the origin, points every step_m. */
octomap::Pointcloud room(float half_m, float step_m)
{
  octomap::Pointcloud pc;
  for (float u = -half_m; u <= half_m; u += step_m)
    for (float v = -half_m; v <= half_m; v += step_m)
      for (float side : { -half_m, half_m })
      {
        pc.push_back(side, u, v);
        pc.push_back(u, side, v);
        pc.push_back(u, v, side);
      }
  return pc;
}

TEST(FastIntegrator, TwoThreadsGiveTheOneThreadTreeAndChangesInAllEightOctants)
{
  // A sensor inside a room around the key-space centre: every stage that threads share (keys,
  // read-out, tree update split into subtrees) sees voxels of all 8 top-level octants; repeated
  // scans from moving origins saturate, prune and expand.
  const octomap::Pointcloud pc = room(1.1f, 0.006f);
  FastIntegrator one(config(0.05, 1)), two(config(0.05, 2));
  auto tree_one = one.makeTree(), tree_two = two.makeTree(), discrete = one.makeTree();
  const octomap::point3d origins[] = { { 0.02f, -0.03f, 0.04f }, { 0.3f, 0.2f, -0.25f }, { -0.4f, -0.1f, 0.3f } };
  for (int r = 0; r < 3; ++r)
    for (const octomap::point3d& o : origins)
    {
      std::vector<spatial_change_detection::builder::CellChange> changes_one, changes_two;
      const IntegrationStats s = one.integrate(pc, o, *tree_one, &changes_one);
      two.integrate(pc, o, *tree_two, &changes_two);
      discrete->insertPointCloud(pc, o, -1., false, true);
      ASSERT_GT(s.free_updates + s.occupied_updates, 10000u);  // enough for the threads to split it
      ASSERT_EQ(changes_two.size(), changes_one.size()) << "round " << r;
      for (std::size_t i = 0; i < changes_one.size(); ++i)
        ASSERT_TRUE(changes_two[i].key == changes_one[i].key && changes_two[i].occupied == changes_one[i].occupied)
            << "change " << i << ", round " << r;
      EXPECT_EQ(tree_two->size(), tree_one->size()) << "round " << r;
      EXPECT_EQ(tree_two->calcNumNodes(), tree_two->size()) << "round " << r;
      EXPECT_TRUE(sameTree(*tree_two, *tree_one)) << "round " << r;
      EXPECT_TRUE(sameTree(*tree_two, *discrete)) << "round " << r;
    }
  for (unsigned i = 0; i < 8; ++i)
    EXPECT_TRUE(tree_two->nodeChildExists(tree_two->getRoot(), i)) << "octant " << i;
}

TEST(FastIntegrator, ScanTooWideForTheMarkGridEqualsInsertPointCloudWithDiscretize)
{
  // Endpoints 30 x 30 x 10 m apart at 5 cm: more cells than the dense grid may take, so the
  // marks live in the hash map and the update codes are sorted instead of read out of the grid.
  octomap::Pointcloud pc = scene();
  for (int i = 0; i < 200; ++i)
    pc.push_back(-15.f + 0.15f * float(i), 15.f - 0.11f * float(i), -5.f + 0.05f * float(i));
  for (int threads : { 1, 2 })
  {
    FastIntegrator integrator(config(0.05, threads));
    auto ours = integrator.makeTree(), discrete = integrator.makeTree();
    const octomap::point3d origin(0.02f, -0.1f, 0.05f);
    integrator.integrate(pc, origin, *ours);
    discrete->insertPointCloud(pc, origin, -1., false, true);
    EXPECT_TRUE(sameTree(*ours, *discrete)) << threads << " thread(s)";
  }
}

TEST(FastIntegrator, CloseToPlainInsertPointCloud)
{
  Comparison c(config(0.02));
  std::size_t occupied_ours = 0, occupied_mismatch = 0, known = 0, state_mismatch = 0;
  c.ours->expand();
  c.plain->expand();
  for (auto it = c.plain->begin_leafs(); it != c.plain->end_leafs(); ++it, ++known)
  {
    octomap::OcTreeNode* n = c.ours->search(it.getKey());
    const bool plain_occ = c.plain->isNodeOccupied(*it);
    state_mismatch += !n || c.ours->isNodeOccupied(n) != plain_occ;
    occupied_mismatch += plain_occ && (!n || !c.ours->isNodeOccupied(n));
  }
  for (auto it = c.ours->begin_leafs(); it != c.ours->end_leafs(); ++it)
    occupied_ours += c.ours->isNodeOccupied(*it);
  EXPECT_EQ(occupied_mismatch, 0u) << "every voxel plain insertPointCloud marks occupied is occupied in ours";
  EXPECT_GT(occupied_ours, 0u);
  // Rays to voxel centres instead of the exact points: a few free voxels at ray fans differ.
  EXPECT_LE(double(state_mismatch) / known, 0.03) << state_mismatch << " of " << known;
  EXPECT_NEAR(double(c.ours->size()) / c.plain->size(), 1.0, 0.05);
}

TEST(FastIntegrator, RejectsBadInputs)
{
  FastIntegrator integrator(config(0.05));
  octomap::OcTree other(0.1);
  EXPECT_THROW(integrator.integrate(wall(1.f), octomap::point3d(0, 0, 0), other), std::invalid_argument);
  auto tree = integrator.makeTree();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(integrator.integrate(wall(1.f), octomap::point3d(nan, 0, 0), *tree), std::invalid_argument);
  IntegratorConfig bad = config(0.05);
  bad.sensor_model.prob_hit = 0.4;
  EXPECT_THROW(FastIntegrator{ bad }, std::invalid_argument);
  bad = config(-1.0);
  EXPECT_THROW(FastIntegrator{ bad }, std::invalid_argument);
  bad = config(0.05);
  bad.sensor_model.clamp_min = 0.99;
  EXPECT_THROW(FastIntegrator{ bad }, std::invalid_argument);
  bad = config(0.05);
  AxisBox inverted;
  inverted.min = octomap::point3d(1, 1, 1);
  inverted.max = octomap::point3d(0, 2, 2);
  bad.crop = inverted;
  EXPECT_THROW(FastIntegrator{ bad }, std::invalid_argument);
}

TEST(FastIntegrator, EmptyCloudLeavesTheTreeEmpty)
{
  FastIntegrator integrator(config(0.05));
  auto tree = integrator.makeTree();
  integrator.integrate(octomap::Pointcloud(), octomap::point3d(0, 0, 0), *tree);
  EXPECT_EQ(tree->size(), 0u);
}

TEST(FastIntegrator, CarveStopLeavesTheVoxelsJustBeforeEachEndpointUntouched)
{
  IntegratorConfig c = config(0.02, 1);
  c.carve_stop_before_endpoint_m = 0.1;
  FastIntegrator plain(config(0.02, 1)), stopped(c);
  auto a = plain.makeTree(), b = stopped.makeTree();
  const octomap::Pointcloud pc = wall(1.5f, 0.2f, 0.005f);
  plain.integrate(pc, octomap::point3d(0, 0, 0), *a);
  const IntegrationStats s = stopped.integrate(pc, octomap::point3d(0, 0, 0), *b);
  EXPECT_TRUE(occupiedAt(*b, 1.5, 0.0, 0.0)) << "endpoints are still occupied";
  EXPECT_EQ(s.occupied_updates, plain.integrate(pc, octomap::point3d(0, 0, 0), *plain.makeTree()).occupied_updates);
  EXPECT_TRUE(freeAt(*a, 1.45, 0.0, 0.0));
  EXPECT_EQ(nodeAt(*b, 1.45, 0.0, 0.0), nullptr) << "within the carve stop: not carved";
  EXPECT_EQ(nodeAt(*b, 1.41, 0.01, 0.01), nullptr) << "within the carve stop: not carved";
  EXPECT_TRUE(freeAt(*b, 1.35, 0.0, 0.0)) << "beyond the carve stop: carved as before";
  EXPECT_TRUE(freeAt(*b, 0.5, 0.0, 0.0));
  // Stopping a ray early is exactly liboctomap's ray cast to the shortened endpoint.
  for (auto it = b->begin_leafs(); it != b->end_leafs(); ++it)
    if (!b->isNodeOccupied(*it))
      ASSERT_LT(it.getCoordinate().x(), 1.5 - 0.1 + 0.02) << "a voxel inside the carve stop was carved";
}

TEST(FastIntegrator, CarveStopZeroIsTheDefaultAndRejectsNegative)
{
  EXPECT_EQ(IntegratorConfig().carve_stop_before_endpoint_m, 0.);
  IntegratorConfig bad = config(0.05);
  bad.carve_stop_before_endpoint_m = -0.01;
  EXPECT_THROW(FastIntegrator{ bad }, std::invalid_argument);
}
