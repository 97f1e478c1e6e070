#pragma once

// Sets of leaf keys for the walks over a cluster's neighbourhood (extent_growth.h): a bit grid
// over the box the walk stays in, or open addressing over packed 48-bit keys for a box too big.
// Why not std::unordered_set: the growth inserts every voxel it looks at, about 80 000 per
// cluster, and its node allocations made the cluster step of the 64-rack bench 2-3x slower.

#include <array>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include "scd_core/cell.h"

namespace spatial_change_detection
{
/// A leaf key as one number: x << 32 | y << 16 | z (no key has the top 16 bits set).
inline std::uint64_t packKey(const octomap::OcTreeKey& key)
{
  return (std::uint64_t{ key[0] } << 32) | (std::uint64_t{ key[1] } << 16) | key[2];
}

class LeafKeySet
{
public:
  /// Adds the key; false if it was there already.
  bool insert(const octomap::OcTreeKey& key)
  {
    if (2 * (size_ + 1) > slots_.size())
      grow();
    return place(packKey(key));
  }

  std::size_t size() const { return size_; }

private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{ 0 };  // no packed key has the top bits set

  static std::size_t slotOf(std::uint64_t packed, std::size_t mask)
  {
    return static_cast<std::size_t>((packed * 0x9E3779B97F4A7C15ull) >> 20) & mask;  // Fibonacci hashing
  }

  bool place(std::uint64_t packed)
  {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = slotOf(packed, mask);; i = (i + 1) & mask)
    {
      if (slots_[i] == packed)
        return false;
      if (slots_[i] == kEmpty)
      {
        slots_[i] = packed;
        ++size_;
        return true;
      }
    }
  }

  void grow()
  {
    std::vector<std::uint64_t> old(slots_.empty() ? 0 : slots_.size() * 2, kEmpty);
    old.swap(slots_);
    if (slots_.empty())
      slots_.assign(1024, kEmpty);
    size_ = 0;
    for (const std::uint64_t packed : old)
      if (packed != kEmpty)
        place(packed);
  }

  std::vector<std::uint64_t> slots_;
  std::size_t size_ = 0;
};
}  // namespace spatial_change_detection

namespace spatial_change_detection
{
/// The same set over a box of keys known in advance, as one bit a key: a few instructions an
/// insert where the hash set needs a multiply and a probe. For boxes up to kMaxKeys keys.
class LeafKeyGrid
{
public:
  static constexpr std::size_t kMaxKeys = std::size_t{ 1 } << 24;  // 2 MiB of bits

  /// The box [lo, hi] (inclusive) of keys.
  LeafKeyGrid(const std::array<int, 3>& lo, const std::array<int, 3>& hi)
    : lo_(lo), hi_(hi), nx_(hi[0] - lo[0] + 1), nxy_(static_cast<std::size_t>(nx_) * (hi[1] - lo[1] + 1)),
      bits_((nxy_ * (hi[2] - lo[2] + 1) + 63) / 64, 0)
  {
  }

  static bool fits(const std::array<int, 3>& lo, const std::array<int, 3>& hi)
  {
    std::size_t keys = 1;
    for (int i = 0; i < 3; ++i)
      keys *= static_cast<std::size_t>(hi[i] - lo[i] + 1);
    return keys <= kMaxKeys;
  }

  /// Adds the key; false if it was there already, or outside the box (never walked into).
  bool insert(const octomap::OcTreeKey& key)
  {
    for (int a = 0; a < 3; ++a)
      if (key[a] < lo_[a] || key[a] > hi_[a])
        return false;
    const std::size_t i = static_cast<std::size_t>(key[0] - lo_[0]) + static_cast<std::size_t>(key[1] - lo_[1]) * nx_ +
                          static_cast<std::size_t>(key[2] - lo_[2]) * nxy_;
    const std::uint64_t bit = std::uint64_t{ 1 } << (i & 63);
    std::uint64_t& word = bits_[i >> 6];
    const bool fresh = (word & bit) == 0;
    word |= bit;
    return fresh;
  }

private:
  std::array<int, 3> lo_, hi_;
  std::size_t nx_, nxy_;
  std::vector<std::uint64_t> bits_;
};

/// The keys of the leaf voxels of the cells (a coarse cell stands for all its leaves), each also
/// put in seen (a LeafKeySet or a LeafKeyGrid); keys already there are left out.
template <class Set>
std::vector<octomap::OcTreeKey> leafKeys(const std::vector<Cell>& cells, Set* seen)
{
  std::vector<octomap::OcTreeKey> keys;
  for (const Cell& cell : cells)
  {
    const octomap::OcTreeKey lo = cell.minKey();
    const int side = 1 << (kMaxDepth - cell.depth);
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < side; ++k)
        {
          const octomap::OcTreeKey key(lo[0] + i, lo[1] + j, lo[2] + k);
          if (seen->insert(key))
            keys.push_back(key);
        }
  }
  return keys;
}
}  // namespace spatial_change_detection
