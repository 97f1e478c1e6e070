/**
 * @file voxel_marks.h
 * @brief Per-scan voxel flags used to deduplicate endpoints and free cells (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_VOXEL_MARKS_H
#define SCD_CORE_BUILDER_VOXEL_MARKS_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <memory>
#include <unordered_map>
#include <vector>

#include <octomap/OcTreeKey.h>

namespace spatial_change_detection
{
namespace builder
{
/** Flags a scan sets on a voxel. */
enum VoxelMark : std::uint8_t
{
  kMarkFree = 1,          ///< a ray crossed it (and it is not occupied)
  kMarkOccupied = 2,      ///< an endpoint inside the crop box lies in it
  kMarkEndpointSeen = 4,  ///< some endpoint lies in it (dedupe of rays)
};

/** Packs a key into 48 bits (x | y << 16 | z << 32). */
inline std::uint64_t packKey(const octomap::OcTreeKey& k)
{
  return std::uint64_t(k[0]) | (std::uint64_t(k[1]) << 16) | (std::uint64_t(k[2]) << 32);
}

inline octomap::OcTreeKey unpackKey(std::uint64_t p)
{
  return octomap::OcTreeKey(p & 0xffff, (p >> 16) & 0xffff, (p >> 32) & 0xffff);
}

/** Smallest b with 2^b >= n. */
inline unsigned ceilLog2(std::size_t n)
{
  unsigned b = 0;
  while ((std::size_t(1) << b) < n)
    ++b;
  return b;
}

/**
 * Dense flags over a key box: one byte per voxel, kept zeroed between scans (the caller clears the
 * cells it touched), so a scan costs what it touches, not the box volume. The x and y extents are
 * rounded up to powers of two so an index turns back into its key with shifts (the traversal
 * steps indices only). The memory comes from calloc: pages are zeroed lazily by the OS, so a big
 * box costs only the pages rays reach. Marking free cells is safe from several threads (see
 * markFree). The
 * caller makes the box one voxel larger than the scan's keys, so ray traversals (which can
 * overshoot the end voxel by one at floating-point ties) stay inside.
 */
class VoxelMarkGrid
{
public:
  VoxelMarkGrid() = default;
  VoxelMarkGrid(const VoxelMarkGrid&) = delete;
  VoxelMarkGrid& operator=(const VoxelMarkGrid&) = delete;
  ~VoxelMarkGrid() { std::free(cells_); }

  /** Bricks of 2^kBrickBits voxels per edge tile the grid (see drainMorton). */
  static constexpr unsigned kBrickBits = 3;

  /**
   * Covers keys lo..hi (inclusive), and more: the box is widened to whole bricks aligned in key
   * space. @return false (grid unusable) if that exceeds max_cells.
   */
  bool reset(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi, std::size_t max_cells)
  {
    constexpr unsigned brick = 1u << kBrickBits;
    for (unsigned a = 0; a < 3; ++a)
      lo_[a] = octomap::key_type(lo[a] & ~(brick - 1));
    bx_ = std::max(kBrickBits, ceilLog2(std::size_t(hi[0]) - lo_[0] + 1));
    by_ = std::max(kBrickBits, ceilLog2(std::size_t(hi[1]) - lo_[1] + 1));
    ez_ = (std::size_t(hi[2]) - lo_[2] + brick) & ~std::size_t(brick - 1);
    const std::size_t cells = (std::size_t(1) << (bx_ + by_)) * ez_;
    if (cells > max_cells)
      return false;
    for (unsigned a = 0; a < 3; ++a)
      bricks_[a] = unsigned(extent(a) >> kBrickBits);
    // Every scan starts with no brick flagged (see brickFlags).
    brick_flags_.assign(std::size_t(bricks_[0]) * bricks_[1] * bricks_[2], 0);
    if (cells > capacity_)
    {
      std::free(cells_);
      cells_ = static_cast<std::uint8_t*>(std::calloc(cells, 1));
      if (!cells_)
        throw std::bad_alloc();
      capacity_ = cells;
    }
    return true;
  }
  bool contains(const octomap::OcTreeKey& k) const
  {
    return k[0] >= lo_[0] && k[1] >= lo_[1] && k[2] >= lo_[2] && (std::size_t(k[0] - lo_[0]) >> bx_) == 0 &&
           (std::size_t(k[1] - lo_[1]) >> by_) == 0 && std::size_t(k[2] - lo_[2]) < ez_;
  }
  std::int64_t index(const octomap::OcTreeKey& k) const
  {
    return std::int64_t(std::size_t(k[0] - lo_[0]) | (std::size_t(k[1] - lo_[1]) << bx_) |
                        (std::size_t(k[2] - lo_[2]) << (bx_ + by_)));
  }
  /** Inverse of index(). */
  octomap::OcTreeKey keyOf(std::int64_t i) const
  {
    const std::size_t u = std::size_t(i);
    return octomap::OcTreeKey(octomap::key_type(lo_[0] + (u & ((std::size_t(1) << bx_) - 1))),
                              octomap::key_type(lo_[1] + ((u >> bx_) & ((std::size_t(1) << by_) - 1))),
                              octomap::key_type(lo_[2] + (u >> (bx_ + by_))));
  }
  /** The key of index 0 (brick-aligned). */
  const octomap::OcTreeKey& low() const { return lo_; }
  /** Voxels covered along axis a (whole bricks). */
  std::size_t extent(unsigned a) const { return a == 0 ? std::size_t(1) << bx_ : a == 1 ? std::size_t(1) << by_ : ez_; }
  /** Bricks along axis a. */
  unsigned bricks(unsigned a) const { return bricks_[a]; }
  /**
   * One byte per brick (x fastest, grid-relative brick coordinates), zeroed by reset(): a scan's
   * cover pass (brick_cover.h) flags the bricks its marks may lie in, so the read-out skips the
   * others without reading their cells.
   */
  std::uint8_t* brickFlags() { return brick_flags_.data(); }
  const std::uint8_t* brickFlags() const { return brick_flags_.data(); }
  /** The cells; for one thread once casting is over (see drainMorton). */
  std::uint8_t* data() { return cells_; }
  /** Index steps per key step on x, y, z. */
  void strides(std::int64_t out[3]) const
  {
    out[0] = 1;
    out[1] = std::int64_t(1) << bx_;
    out[2] = std::int64_t(1) << (bx_ + by_);
  }
  /** @return the flags before setting bits. No atomic read-modify-write: threads may only set distinct cells. */
  std::uint8_t setBits(std::int64_t i, std::uint8_t bits)
  {
    const std::uint8_t before = cells_[i];
    cells_[i] = std::uint8_t(before | bits);
    return before;
  }
  /**
   * @return true if this call marked the voxel free (it was neither free nor occupied). From
   * several threads, two can both return true for the same voxel (relaxed load and store, no
   * read-modify-write: a locked instruction per new voxel cost ~10 % of the casting time); the
   * caller removes such duplicates. The other bits are not written while casting, so none is lost.
   */
  bool markFree(std::int64_t i)
  {
    const std::uint8_t before = __atomic_load_n(&cells_[i], __ATOMIC_RELAXED);
    if (before & (kMarkFree | kMarkOccupied))
      return false;
    __atomic_store_n(&cells_[i], std::uint8_t(before | kMarkFree), __ATOMIC_RELAXED);
    return true;
  }
  void clear(std::int64_t i) { __atomic_store_n(&cells_[i], std::uint8_t(0), __ATOMIC_RELAXED); }
  /** clear() of each index, with the cell pointer in a register (byte stores may alias cells_). */
  template <class Indices>
  void clearEach(const Indices& indices)
  {
    std::uint8_t* const cells = cells_;
    for (const std::int64_t i : indices)
      __atomic_store_n(&cells[i], std::uint8_t(0), __ATOMIC_RELAXED);
  }

  /**
   * markFree for the casting loop, without a branch: the store goes to a scratch byte when the
   * voxel is not new (a store to every crossed voxel would make the threads' cores fight over the
   * cache lines near the sensor, which every ray crosses). Holds a copy of the cell pointer, as
   * byte stores may alias any member and a loop calling the member would reload cells_ each time.
   */
  struct FreeMarker
  {
    std::uint8_t* cells;
    std::uint8_t* scratch;  // the caller's, one per thread
    bool markFree(std::int64_t i) const
    {
      const std::uint8_t before = __atomic_load_n(&cells[i], __ATOMIC_RELAXED);
      const unsigned seen = before & (kMarkFree | kMarkOccupied);
      std::uint8_t* target = scratch;
#if defined(__x86_64__)
      // A conditional move the compiler cannot turn back into a branch (GCC did, in the hot loop).
      // The test on the byte itself: a masked copy to test cost two more instructions a voxel.
      static_assert((kMarkFree | kMarkOccupied) == 3, "the test's mask");
      asm("testb $3, %b[before]\n\tcmovz %[cell], %[target]"
          : [target] "+r"(target)
          : [before] "q"(before), [cell] "r"(&cells[i])
          : "cc");
#else
      target = seen == 0 ? &cells[i] : scratch;
#endif
      __atomic_store_n(target, std::uint8_t(before | kMarkFree), __ATOMIC_RELAXED);
      return seen == 0;
    }
  };
  FreeMarker freeMarker(std::uint8_t* scratch) const { return { cells_, scratch }; }

private:
  std::uint8_t* cells_ = nullptr;  // calloc'ed; accessed with relaxed atomics while casting
  std::vector<std::uint8_t> brick_flags_;
  unsigned bricks_[3] = { 0, 0, 0 };
  std::size_t capacity_ = 0;
  octomap::OcTreeKey lo_;
  unsigned bx_ = 0, by_ = 0;
  std::size_t ez_ = 0;
};

/** The same interface on a hash map, for scans whose bounding box is too big for the grid. */
class VoxelMarkMap
{
public:
  bool contains(const octomap::OcTreeKey&) const { return true; }
  /** The packed key, which is linear in the key: strides 1, 2^16, 2^32. */
  std::int64_t index(const octomap::OcTreeKey& k) const { return std::int64_t(packKey(k)); }
  void strides(std::int64_t out[3]) const
  {
    out[0] = 1;
    out[1] = std::int64_t(1) << 16;
    out[2] = std::int64_t(1) << 32;
  }
  std::uint8_t setBits(std::int64_t i, std::uint8_t bits)
  {
    std::uint8_t& v = marks_[i];
    const std::uint8_t before = v;
    v |= bits;
    return before;
  }
  bool markFree(std::int64_t i)
  {
    std::uint8_t& v = marks_[i];
    if (v & (kMarkFree | kMarkOccupied))
      return false;
    v |= kMarkFree;
    return true;
  }
  void clear(std::int64_t i) { marks_.erase(i); }
  template <class Indices>
  void clearEach(const Indices& indices)
  {
    for (const std::int64_t i : indices)
      marks_.erase(i);
  }
  VoxelMarkMap& freeMarker(std::uint8_t*) { return *this; }
  octomap::OcTreeKey keyOf(std::int64_t i) const { return unpackKey(std::uint64_t(i)); }

private:
  std::unordered_map<std::int64_t, std::uint8_t> marks_;
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_VOXEL_MARKS_H
