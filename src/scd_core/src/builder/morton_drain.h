/**
 * @file morton_drain.h
 * @brief Reads a scan's marked voxels out of the dense mark grid already in Morton order (private
 *        to scd_builder): the free and occupied update codes without sorting them.
 */
#ifndef SCD_CORE_BUILDER_MORTON_DRAIN_H
#define SCD_CORE_BUILDER_MORTON_DRAIN_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "brick_cover.h"
#include "morton_update.h"
#include "ray_caster.h"
#include "thread_team.h"
#include "voxel_marks.h"

namespace spatial_change_detection
{
namespace builder
{
namespace drain_detail
{
constexpr unsigned kBrickBits = VoxelMarkGrid::kBrickBits;  // 8 voxels per brick edge
constexpr unsigned kKeyBits = 16;

/** Morton index (x bit 0, y bit 1, z bit 2, ...) of a voxel within its brick. */
constexpr std::array<std::uint16_t, 8> makeSpread3()
{
  std::array<std::uint16_t, 8> t{};
  for (unsigned v = 0; v < 8; ++v)
    for (unsigned b = 0; b < kBrickBits; ++b)
      if (v & (1u << b))
        t[v] |= std::uint16_t(1u << (3 * b));
  return t;
}
constexpr std::array<std::uint16_t, 8> kSpread3 = makeSpread3();

constexpr std::uint64_t kLowBytes = 0x0101010101010101ull;

/** Bit 0 of each byte of v (each byte 0 or 1) to bit i for byte i. */
inline unsigned gatherLowBits(std::uint64_t v)
{
  return unsigned((v * 0x0102040810204080ull) >> 56);
}

/** Bits b of a 4-bit x mask at the Morton offsets of x = b (0, 1, 8, 9). */
constexpr std::array<std::uint64_t, 16> makeNibbleSpread()
{
  std::array<std::uint64_t, 16> t{};
  for (unsigned v = 0; v < 16; ++v)
    for (unsigned b = 0; b < 4; ++b)
      if (v & (1u << b))
        t[v] |= std::uint64_t(1) << kSpread3[b];
  return t;
}
constexpr std::array<std::uint64_t, 16> kNibbleSpread = makeNibbleSpread();

class Drain
{
public:
  Drain(VoxelMarkGrid& grid, const KeyBox* crop, std::vector<std::uint64_t>* codes)
    : grid_(grid), crop_(crop), codes_(codes)
  {
    for (unsigned a = 0; a < 3; ++a)
    {
      lo_[a] = unsigned(grid.low()[a]) >> kBrickBits;
      hi_[a] = lo_[a] + unsigned(grid.extent(a) >> kBrickBits) - 1;
    }
  }

  /** Visits the bricks of the node at brick coordinates corner, edge 2^level bricks, in Morton order. */
  void node(const unsigned corner[3], unsigned level)
  {
    forEachNode(corner, level, 0, [this](const unsigned* c) { brick(c); });
  }

  /**
   * Calls visit(corner) for each node of edge 2^at_level bricks inside the node at corner (edge
   * 2^level bricks) that overlaps the grid, in Morton order.
   */
  template <class Visit>
  void forEachNode(const unsigned corner[3], unsigned level, unsigned at_level, const Visit& visit) const
  {
    const unsigned size = 1u << level;
    for (unsigned a = 0; a < 3; ++a)
      if (corner[a] > hi_[a] || corner[a] + size - 1 < lo_[a])
        return;
    if (level == at_level)
    {
      visit(corner);
      return;
    }
    const unsigned half = size >> 1;
    for (unsigned c = 0; c < 8; ++c)
    {
      const unsigned child[3] = { corner[0] + (c & 1u) * half, corner[1] + ((c >> 1) & 1u) * half,
                                  corner[2] + ((c >> 2) & 1u) * half };
      forEachNode(child, level - 1, at_level, visit);
    }
  }

private:
  void brick(const unsigned b[3])
  {
    if (!(grid_.brickFlags()[(std::size_t(b[2] - lo_[2]) * grid_.bricks(1) + (b[1] - lo_[1])) * grid_.bricks(0) +
                             (b[0] - lo_[0])] &
          cover_detail::kCovered))
      return;  // no mark can lie in it (coverBricks)
    // The brick's 64 rows of 8 voxels along x (8-byte aligned: see VoxelMarkGrid::reset).
    std::uint64_t rows[64];
    std::uint64_t any = 0;
    const octomap::OcTreeKey corner(octomap::key_type(b[0] << kBrickBits), octomap::key_type(b[1] << kBrickBits),
                                    octomap::key_type(b[2] << kBrickBits));
    const std::int64_t first = grid_.index(corner);
    std::int64_t strides[3];
    grid_.strides(strides);
    std::uint8_t* cells = grid_.data();
    for (unsigned z = 0; z < 8; ++z)
      for (unsigned y = 0; y < 8; ++y)
      {
        std::uint64_t& row = rows[z * 8 + y];
        std::memcpy(&row, cells + first + y * strides[1] + z * strides[2], sizeof row);
        any |= row;
      }
    if (any == 0)
      return;
    std::uint64_t marked[8] = {}, occupied[8] = {};
    for (unsigned r = 0; r < 64; ++r)
    {
      const std::uint64_t row = rows[r];
      if (row == 0)
        continue;
      std::memset(cells + first + (r & 7u) * strides[1] + (r >> 3) * strides[2], 0, sizeof row);
      // All 8 voxels of the row at once (a loop per marked byte had a trip count no branch
      // predictor guesses): one bit per voxel, x = bit x. Endpoints seen but not updated (out of
      // range or outside the crop box) carry neither flag.
      static_assert(kMarkFree == 1 && kMarkOccupied == 2, "the flags are bits 0 and 1 of each byte");
      const std::uint64_t flags = row & kLowBytes * (kMarkFree | kMarkOccupied);
      const unsigned updated = gatherLowBits((flags | (flags >> 1)) & kLowBytes);
      const unsigned hit = gatherLowBits((row >> 1) & kLowBytes);
      // In Morton order within the brick, x = 0..3 of a row lands in word yz >> 6 at offsets
      // {0, 1, 8, 9} from yz & 63, and x = 4..7 likewise one word up (yz never has bit 6).
      const unsigned yz = (kSpread3[r & 7u] << 1) | (kSpread3[r >> 3] << 2);
      const unsigned w = yz >> 6, at = yz & 63u;
      marked[w] |= kNibbleSpread[updated & 15u] << at;
      marked[w + 1] |= kNibbleSpread[updated >> 4] << at;
      occupied[w] |= kNibbleSpread[hit & 15u] << at;
      occupied[w + 1] |= kNibbleSpread[hit >> 4] << at;
    }
    const std::uint64_t base = updateCode(corner, false);  // the corner's low 3 bits per axis are 0
    for (unsigned w = 0; w < 8; ++w)
      for (std::uint64_t bits = marked[w]; bits != 0; bits &= bits - 1)
      {
        const unsigned t = unsigned(__builtin_ctzll(bits));
        const std::uint64_t m = std::uint64_t(w) * 64 + t;
        const bool hit = (occupied[w] >> t) & 1u;
        const std::uint64_t code = base | (m << 1) | (hit ? 1u : 0u);
        if (crop_ && !hit)
        {
          const octomap::OcTreeKey k(octomap::key_type(corner[0] | (m & 1u) | ((m >> 2) & 2u) | ((m >> 4) & 4u)),
                                     octomap::key_type(corner[1] | ((m >> 1) & 1u) | ((m >> 3) & 2u) | ((m >> 5) & 4u)),
                                     octomap::key_type(corner[2] | ((m >> 2) & 1u) | ((m >> 4) & 2u) | ((m >> 6) & 4u)));
          if (!crop_->contains(k))
            continue;
        }
        codes_->push_back(code);
      }
  }

  VoxelMarkGrid& grid_;
  const KeyBox* crop_;
  std::vector<std::uint64_t>* codes_;
  unsigned lo_[3], hi_[3];  // the grid's bricks [brick coordinates]
};
}  // namespace drain_detail

/**
 * Appends updateCode(key, occupied) of every voxel marked free or occupied to *codes, ascending
 * (the order applySortedUpdates needs), and zeroes every mark of the grid. With crop, free voxels
 * outside it (a ray's face tie) are left out. The grid is walked brick by brick (8^3 voxels,
 * aligned in key space, see VoxelMarkGrid::reset) in Morton order of the bricks, skipping empty
 * ones, and within a brick in Morton order: a scan's bricks number a few ten thousand, its
 * updates several hundred thousand, and sorting those cost a fifth of a frame.
 */
inline void drainMorton(VoxelMarkGrid& grid, const KeyBox* crop, std::vector<std::uint64_t>* codes)
{
  drain_detail::Drain drain(grid, crop, codes);
  const unsigned root[3] = { 0, 0, 0 };
  drain.node(root, drain_detail::kKeyBits - drain_detail::kBrickBits);
}

/** drainMorton's result in pieces, for several threads; kept between scans. */
struct DrainPieces
{
  static constexpr unsigned kLevel = 2;                 // 4^3 bricks, 32^3 voxels a piece
  std::vector<std::array<unsigned, 3>> corners;         // pieces overlapping the grid, Morton order
  std::vector<std::vector<std::uint64_t>> codes;        // per piece (the first corners.size())
  std::size_t total = 0;                                // codes in all pieces
};

/**
 * drainMorton on `threads` threads, leaving the codes in pieces: the grid's nodes of 32^3 voxels
 * (a tree node at depth 11; disjoint blocks of cells) are read out as the threads take them, each
 * into its own list. The lists in order hold what drainMorton appends; they are not copied into
 * one (the tree update takes them as they are, see ParallelUpdate).
 */
inline void drainMortonPieces(VoxelMarkGrid& grid, const KeyBox* crop, int threads, DrainPieces* pieces)
{
  const unsigned root[3] = { 0, 0, 0 };
  pieces->corners.clear();
  std::vector<std::uint64_t> none;
  drain_detail::Drain(grid, crop, &none)
      .forEachNode(root, drain_detail::kKeyBits - drain_detail::kBrickBits, DrainPieces::kLevel,
                   [pieces](const unsigned* c) { pieces->corners.push_back({ c[0], c[1], c[2] }); });
  const std::size_t n = pieces->corners.size();
  if (pieces->codes.size() < n)
    pieces->codes.resize(n);
  forEachOnThreads(threads, n, [&](int, std::size_t i) {
    std::vector<std::uint64_t>* piece = &pieces->codes[i];
    piece->clear();
    drain_detail::Drain(grid, crop, piece).node(pieces->corners[i].data(), DrainPieces::kLevel);
  });
  pieces->total = 0;
  for (std::size_t i = 0; i < n; ++i)
    pieces->total += pieces->codes[i].size();
}

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_MORTON_DRAIN_H
