// ParallelUpdate: the tree update shared out over threads gives the tree, node count and change
// list of the one-thread descent (applySortedUpdates), through creation, expansion of pruned
// leaves, saturation and pruning, with updates in all 8 top-level octants.
#include <algorithm>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../../src/builder/morton_update.h"
#include "../../src/builder/parallel_update.h"

namespace sb = spatial_change_detection::builder;

namespace
{
std::string serialise(const octomap::OcTree& tree)
{
  std::stringstream s;
  tree.writeData(s);
  return s.str();
}

/**
 * Round r's codes: every key of a cube of 2 * half keys a side around the key-space centre (so
 * in all 8 octants) as a miss, except a random third of them as hits on rounds 3 and 7 (the
 * misses before have pruned the cube, the hits expand it again, the misses after saturate and
 * prune it once more, and then abort early at the clamping bound).
 */
std::vector<std::uint64_t> roundCodes(int r, int half, std::mt19937* rng)
{
  std::vector<std::uint64_t> codes;
  std::bernoulli_distribution hit(1. / 3.);
  for (int x = -half; x < half; ++x)
    for (int y = -half; y < half; ++y)
      for (int z = -half; z < half; ++z)
        codes.push_back(sb::updateCode(octomap::OcTreeKey(32768 + x, 32768 + y, 32768 + z), (r == 3 || r == 7) && hit(*rng)));
  std::sort(codes.begin(), codes.end());
  return codes;
}

bool sameChanges(const std::vector<sb::CellChange>& a, const std::vector<sb::CellChange>& b)
{
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](const auto& p, const auto& q) {
           return p.key == q.key && p.occupied == q.occupied;
         });
}
}  // namespace

TEST(ParallelUpdate, EqualsTheOneThreadDescentOverRoundsOfPruningAndExpansion)
{
  for (int threads : { 2, 3 })
  {
    octomap::OcTree serial(0.05), parallel(0.05);
    sb::ParallelUpdate update;
    std::mt19937 rng{ unsigned(threads) };
    std::size_t max_size = 0;
    for (int r = 0; r < 20; ++r)
    {
      const std::vector<std::uint64_t> codes = roundCodes(r, 24, &rng);
      std::vector<sb::CellChange> serial_changes, parallel_changes;
      sb::applySortedUpdates(serial, codes, &serial_changes);
      update.apply(parallel, codes, threads, &parallel_changes);
      max_size = std::max(max_size, serial.size());
      ASSERT_EQ(parallel.size(), serial.size()) << threads << " threads, round " << r;
      ASSERT_EQ(parallel.calcNumNodes(), serial.size()) << threads << " threads, round " << r;
      ASSERT_TRUE(serialise(parallel) == serialise(serial)) << threads << " threads, round " << r;
      ASSERT_TRUE(sameChanges(parallel_changes, serial_changes)) << threads << " threads, round " << r;
    }
    // The rounds did prune: the tree shrank from its largest.
    EXPECT_LT(serial.size(), max_size) << threads << " threads";
    for (unsigned i = 0; i < 8; ++i)
      EXPECT_TRUE(serial.nodeChildExists(serial.getRoot(), i)) << "octant " << i;
  }
}

TEST(ParallelUpdate, StartsAnEmptyTreeAsTheOneThreadDescent)
{
  std::mt19937 rng(7);
  const std::vector<std::uint64_t> codes = roundCodes(3, 20, &rng);
  octomap::OcTree serial(0.1), parallel(0.1);
  std::vector<sb::CellChange> serial_changes, parallel_changes;
  sb::applySortedUpdates(serial, codes, &serial_changes);
  sb::ParallelUpdate().apply(parallel, codes, 2, &parallel_changes);
  EXPECT_EQ(parallel.size(), serial.size());
  EXPECT_EQ(parallel.calcNumNodes(), serial.size());
  EXPECT_TRUE(serialise(parallel) == serialise(serial));
  EXPECT_TRUE(sameChanges(parallel_changes, serial_changes));
  EXPECT_EQ(serial_changes.size(), codes.size());  // every voxel was unknown
}
