// The private batch-update helpers: Morton codes round-trip and sortCodes sorts like std::sort,
// also for keys straddling a key-space half (the split path).
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "../../src/builder/morton_update.h"

namespace sb = spatial_change_detection::builder;

namespace
{
/** Unique codes of keys in centre +- half per axis (centre 32768 straddles the key-space half). */
std::vector<std::uint64_t> randomCodes(std::size_t n, int centre, int half, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(-half, half);
  std::vector<std::uint64_t> codes;
  for (std::size_t i = 0; i < n; ++i)
    codes.push_back(sb::updateCode(octomap::OcTreeKey(centre + d(rng), centre + d(rng), 40000 + d(rng)), i % 3 == 0));
  std::sort(codes.begin(), codes.end());
  codes.erase(std::unique(codes.begin(), codes.end(), [](auto a, auto b) { return a >> 1 == b >> 1; }), codes.end());
  std::shuffle(codes.begin(), codes.end(), rng);
  return codes;
}
}  // namespace

TEST(MortonUpdate, KeyOfCodeInvertsUpdateCode)
{
  const octomap::OcTreeKey k(12345, 32768, 65535);
  EXPECT_EQ(sb::keyOfCode(sb::updateCode(k, true)), k);
  EXPECT_EQ(sb::updateCode(k, true), sb::updateCode(k, false) | 1u);
}

TEST(MortonUpdate, SortCodesMatchesStdSortWithAndWithoutStraddlingKeys)
{
  for (int centre : { 32768, 33000, 20000 })
    for (int half : { 3, 150, 3000 })
    {
      std::vector<std::uint64_t> codes = randomCodes(20000, centre, half, unsigned(centre + half)), expected = codes,
                                 scratch;
      std::sort(expected.begin(), expected.end());
      sb::sortCodes(&codes, &scratch);
      EXPECT_EQ(codes, expected) << "centre " << centre << ", half " << half;
    }
}
