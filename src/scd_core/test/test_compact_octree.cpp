// The compact tree holds what liboctomap's OcTree holds (read from the tree or straight from .bt/.ot
// files), and detection on it gives the OcTree's clusters exactly (random trees, fixed seeds).
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include <octomap/ColorOcTree.h>
#include <gtest/gtest.h>

#include "scene.h"
#include "scd_core/compact_octree.h"
#include "scd_core/detection.h"
#include "scd_core/octree_io.h"

namespace scd = spatial_change_detection;

namespace
{
constexpr double kRes = 0.05;
constexpr int kVoxels = 32;  // domain edge [voxels]

/// A shared layout plus a variant's own changes, as a model and a target of one site.
std::unique_ptr<octomap::OcTree> randomTree(unsigned seed, unsigned variant)
{
  std::mt19937 base(seed);
  auto tree = std::make_unique<octomap::OcTree>(kRes);
  scd_test::addRandomBlocks(&base, tree.get(), kVoxels, 70, 0.4);
  std::mt19937 change(seed * 7919u + variant);
  scd_test::addRandomBlocks(&change, tree.get(), kVoxels, 15, 0.4);
  scd_test::addWeakVoxels(&change, tree.get(), kVoxels, seed % 2 ? 120 : 0);
  scd_test::finish(tree.get());
  return tree;
}

/// Every node: same children and same log-odds, recursively.
void expectSameNodes(const octomap::OcTree& a, const octomap::OcTreeNode* na, const scd::CompactOcTree& b,
                     const scd::CompactOcTreeNode* nb, int* mismatches)
{
  if (na->getLogOdds() != nb->getLogOdds() || a.nodeHasChildren(na) != b.nodeHasChildren(nb))
  {
    ++*mismatches;
    return;
  }
  if (!a.nodeHasChildren(na))
    return;
  for (unsigned pos = 0; pos < 8; ++pos)
  {
    if (a.nodeChildExists(na, pos) != b.nodeChildExists(nb, pos))
      ++*mismatches;
    else if (a.nodeChildExists(na, pos))
      expectSameNodes(a, a.getNodeChild(na, pos), b, b.getNodeChild(nb, pos), mismatches);
  }
}

void expectSameTree(const octomap::OcTree& a, const scd::CompactOcTree& b, const std::string& what)
{
  ASSERT_EQ(a.getRoot() == nullptr, b.getRoot() == nullptr) << what;
  EXPECT_EQ(a.getResolution(), b.getResolution()) << what;
  EXPECT_EQ(a.getOccupancyThresLog(), b.getOccupancyThresLog()) << what;
  if (!a.getRoot())
    return;
  EXPECT_EQ(a.size(), b.size()) << what;
  int mismatches = 0;
  expectSameNodes(a, a.getRoot(), b, b.getRoot(), &mismatches);
  EXPECT_EQ(mismatches, 0) << what;
}

void expectSameClusters(const scd::DetectionResult& a, const scd::DetectionResult& b, const std::string& what)
{
  ASSERT_TRUE(a.ok()) << a.error;
  ASSERT_TRUE(b.ok()) << b.error;
  ASSERT_EQ(a.clusters.size(), b.clusters.size()) << what;
  for (std::size_t i = 0; i < a.clusters.size(); ++i)
  {
    const scd::Cluster &x = a.clusters[i], &y = b.clusters[i];
    EXPECT_EQ(x.kind, y.kind) << what << " cluster " << i;
    EXPECT_EQ(x.cells, y.cells) << what << " cluster " << i;
    EXPECT_EQ(x.center, y.center) << what << " cluster " << i;
    EXPECT_EQ(x.min, y.min) << what;
    EXPECT_EQ(x.max, y.max) << what;
    EXPECT_EQ(x.volume_m3, y.volume_m3) << what;
    EXPECT_EQ(x.cell_count, y.cell_count) << what;
  }
}

/// The defaults or SPEC, with random ratios, tolerance, margins, searchable box, line of sight and
/// threads: every step the compact path shares with the OcTree path.
scd::DetectionConfig randomConfig(std::mt19937* rng)
{
  std::bernoulli_distribution coin(0.5);
  scd::DetectionConfig config = coin(*rng) ? scd::DetectionConfig{} : scd::DetectionConfig::spec();
  const double ratios[] = { 0.0, 0.1, 0.25, 0.5 };
  const double tolerances[] = { 0.0, 0.05, 0.1, 0.12 };
  std::uniform_int_distribution<int> pick(0, 3);
  config.exceeding_ratio = ratios[pick(*rng)];
  config.missing_ratio = ratios[pick(*rng)];
  config.tolerance_m = tolerances[pick(*rng)];
  config.min_cells = 1;
  config.min_extent_m = 0.0;
  config.min_width_m = 0.0;
  config.num_threads = coin(*rng) ? 1 : 2;
  if (coin(*rng))
  {
    std::uniform_real_distribution<double> corner(0.0, kVoxels * kRes);
    const double a = corner(*rng), b = corner(*rng);
    config.searchable = scd::SearchableBox{ "world", scd::BoundingBox::fromMinMax({ 0.12, std::min(a, b), -1 },
                                                                                  { 1.43, std::max(a, b), 9 }) };
  }
  if (coin(*rng))
    config.viewpoints_m = { { -0.5, 0.8, 0.8 }, { 2.1, 0.3, 1.2 } };
  return config;
}

std::string tempPath(const std::string& name)
{
  return testing::TempDir() + "scd_compact_" + std::to_string(::getpid()) + "_" + name;
}
}  // namespace

TEST(CompactOcTree, HoldsTheNodesOfTheOcTree)
{
  for (unsigned seed = 1; seed <= 20; ++seed)
  {
    const auto tree = randomTree(seed, 1);
    const scd::CompactOcTree compact(*tree);
    expectSameTree(*tree, compact, "seed " + std::to_string(seed));
    // search(): the same leaf (or none) for every key of the domain and around it.
    int differing = 0;
    for (int i = -2; i < kVoxels + 2; ++i)
      for (int j = -2; j < kVoxels + 2; j += 3)
        for (int k = -2; k < kVoxels + 2; k += 5)
        {
          const double x = (i + 0.5) * kRes, y = (j + 0.5) * kRes, z = (k + 0.5) * kRes;
          const octomap::OcTreeNode* a = tree->search(x, y, z);
          const scd::CompactOcTreeNode* b = compact.search(x, y, z);
          differing += (a == nullptr) != (b == nullptr) || (a && a->getLogOdds() != b->getLogOdds());
        }
    EXPECT_EQ(differing, 0) << "seed " << seed;
    EXPECT_LT(compact.memoryUsage(), tree->memoryUsage() / 2);  // 9 bytes a node; liboctomap 16 + 64 per inner node
  }
}

TEST(CompactOcTree, ReadsFilesAsReadOcTreeFileDoes)
{
  for (unsigned seed = 1; seed <= 8; ++seed)
  {
    const auto tree = randomTree(seed, 2);
    for (const char* ext : { ".bt", ".ot" })
    {
      const std::string path = tempPath(std::to_string(seed) + ext);
      ASSERT_TRUE(scd::writeOcTreeFile(*tree, path));
      std::string error;
      const auto liboctomap = scd::readOcTreeFile(path, &error);
      ASSERT_TRUE(liboctomap) << error;
      const auto compact = scd::readCompactOcTreeFile(path, &error);
      ASSERT_TRUE(compact) << error;
      expectSameTree(*liboctomap, *compact, path);
      std::remove(path.c_str());
    }
  }
}

TEST(CompactOcTree, ReadsOtherTreeClassesAsToOcTreeConverts)
{
  std::mt19937 rng(5);
  octomap::ColorOcTree color(kRes);
  std::uniform_int_distribution<int> voxel(0, kVoxels - 1);
  const float values[] = { -2.0f, -0.4f, 0.3f, 3.5f };
  for (int i = 0; i < 400; ++i)
    color.setNodeValue((voxel(rng) + 0.5) * kRes, (voxel(rng) + 0.5) * kRes, (voxel(rng) + 0.5) * kRes,
                       values[i % 4], true);
  color.updateInnerOccupancy();
  const std::string path = tempPath("color.ot");
  {
    std::ofstream out(path, std::ios::binary);
    ASSERT_TRUE(color.write(out));
  }
  std::string error;
  const auto liboctomap = scd::readOcTreeFile(path, &error);
  ASSERT_TRUE(liboctomap) << error;
  const auto compact = scd::readCompactOcTreeFile(path, &error);
  ASSERT_TRUE(compact) << error;
  expectSameTree(*liboctomap, *compact, path);
  std::remove(path.c_str());
}

TEST(CompactOcTree, RejectsWhatReadOcTreeFileRejects)
{
  const std::string path = tempPath("bad.bt");
  {
    std::ofstream out(path, std::ios::binary);
    out << "# Octomap OcTree binary file\nid OcTree\nsize 3\nres 0.05\ndata\n" << std::string("\xff\xff\x03", 3);
  }
  std::string error;
  EXPECT_FALSE(scd::readOcTreeFile(path, &error));
  EXPECT_FALSE(scd::readCompactOcTreeFile(path, &error));
  EXPECT_NE(error.find("malformed binary data"), std::string::npos) << error;
  EXPECT_FALSE(scd::readCompactOcTreeFile(tempPath("absent.bt"), &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
  std::remove(path.c_str());
}

TEST(CompactOcTree, EmptyTreesGiveNothing)
{
  const octomap::OcTree empty(kRes);
  const scd::CompactOcTree compact(empty);
  EXPECT_EQ(compact.getRoot(), nullptr);
  const auto result = scd::detectOctreeChanges(compact, scd::CompactOcTree(*randomTree(1, 1)), scd::DetectionConfig{});
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_TRUE(result.clusters.empty());
}

TEST(CompactOcTree, DetectionGivesTheClustersOfTheOcTreePath)
{
  std::size_t total_clusters = 0;
  for (unsigned seed = 1; seed <= 60; ++seed)
  {
    const auto model = randomTree(seed, 1), target = randomTree(seed, 2);
    const scd::CompactOcTree compact_model(*model), compact_target(*target);
    std::mt19937 rng(seed);
    const scd::DetectionConfig config = randomConfig(&rng);
    const auto liboctomap = scd::detectOctreeChanges(*model, *target, config);
    expectSameClusters(liboctomap, scd::detectOctreeChanges(compact_model, compact_target, config),
                       "seed " + std::to_string(seed));
    total_clusters += liboctomap.clusters.size();
  }
  EXPECT_GT(total_clusters, 60u);  // the trees really differ: the comparison is not vacuous
}

TEST(CompactOcTree, DetectionFromFilesGivesTheClustersOfTheOcTreePath)
{
  for (unsigned seed = 61; seed <= 66; ++seed)
  {
    const std::string model_path = tempPath("m.bt"), target_path = tempPath("t.ot");
    ASSERT_TRUE(scd::writeOcTreeFile(*randomTree(seed, 1), model_path));
    ASSERT_TRUE(scd::writeOcTreeFile(*randomTree(seed, 2), target_path));
    std::string error;
    const auto model = scd::readOcTreeFile(model_path, &error), target = scd::readOcTreeFile(target_path, &error);
    const auto compact_model = scd::readCompactOcTreeFile(model_path, &error);
    const auto compact_target = scd::readCompactOcTreeFile(target_path, &error);
    ASSERT_TRUE(model && target && compact_model && compact_target) << error;
    const scd::DetectionConfig config;  // the defaults, as `detect` runs them
    expectSameClusters(scd::detectOctreeChanges(*model, *target, config),
                       scd::detectOctreeChanges(*compact_model, *compact_target, config), "seed " + std::to_string(seed));
    std::remove(model_path.c_str());
    std::remove(target_path.c_str());
  }
}

TEST(CompactOcTree, RefusesThesisAndRegistration)
{
  const scd::CompactOcTree model(*randomTree(3, 1)), target(*randomTree(3, 2));
  scd::DetectionConfig config;
  config.algorithm = scd::Algorithm::Thesis;
  EXPECT_FALSE(scd::detectOctreeChanges(model, target, config).ok());
  config = scd::DetectionConfig{};
  config.registration_max_shift_m = 0.1;
  const auto result = scd::detectOctreeChanges(model, target, config);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error.find("registration"), std::string::npos) << result.error;
}
