/**
 * @file voxel_marks.h
 * @brief Per-scan voxel flags used to deduplicate endpoints and free cells (private to scd_builder).
 */
#ifndef SPATIAL_CHANGE_DETECTION_BUILDER_VOXEL_MARKS_H
#define SPATIAL_CHANGE_DETECTION_BUILDER_VOXEL_MARKS_H

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <unordered_map>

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

/**
 * Dense flags over a key box: one byte per voxel, kept zeroed between scans (the caller clears the
 * cells it touched), so a scan costs what it touches, not the box volume. Marking free cells is
 * safe from several threads. The caller makes the box one voxel larger than the scan's keys, so
 * ray traversals (which can overshoot the end voxel by one at floating-point ties) stay inside.
 */
class VoxelMarkGrid
{
public:
  /** Covers keys lo..hi (inclusive). @return false (grid unusable) if that exceeds max_cells. */
  bool reset(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi, std::size_t max_cells)
  {
    lo_ = lo;
    ex_ = std::size_t(hi[0]) - lo[0] + 1;
    ey_ = std::size_t(hi[1]) - lo[1] + 1;
    ez_ = std::size_t(hi[2]) - lo[2] + 1;
    const std::size_t cells = ex_ * ey_ * ez_;
    if (cells > max_cells)
      return false;
    if (cells > capacity_)
    {
      cells_.reset(new std::atomic<std::uint8_t>[cells]);
      for (std::size_t i = 0; i < cells; ++i)
        cells_[i].store(0, std::memory_order_relaxed);
      capacity_ = cells;
    }
    return true;
  }
  bool contains(const octomap::OcTreeKey& k) const
  {
    return k[0] >= lo_[0] && k[1] >= lo_[1] && k[2] >= lo_[2] && std::size_t(k[0] - lo_[0]) < ex_ &&
           std::size_t(k[1] - lo_[1]) < ey_ && std::size_t(k[2] - lo_[2]) < ez_;
  }
  std::int64_t index(const octomap::OcTreeKey& k) const
  {
    return std::int64_t(std::size_t(k[0] - lo_[0]) + ex_ * (std::size_t(k[1] - lo_[1]) + ey_ * std::size_t(k[2] - lo_[2])));
  }
  /** Index steps per key step on x, y, z. */
  void strides(std::int64_t out[3]) const
  {
    out[0] = 1;
    out[1] = std::int64_t(ex_);
    out[2] = std::int64_t(ex_ * ey_);
  }
  /** @return the flags before setting bits. Single-threaded use only (no read-modify-write). */
  std::uint8_t setBits(std::int64_t i, std::uint8_t bits)
  {
    const std::uint8_t before = cells_[i].load(std::memory_order_relaxed);
    if ((before & bits) != bits)
      cells_[i].store(before | bits, std::memory_order_relaxed);
    return before;
  }
  /** @return true if this call marked the voxel free (it was neither free nor occupied). */
  bool markFree(std::int64_t i)
  {
    // The plain load first keeps the common "already marked" case free of atomic writes.
    if (cells_[i].load(std::memory_order_relaxed) & (kMarkFree | kMarkOccupied))
      return false;
    return !(cells_[i].fetch_or(kMarkFree, std::memory_order_relaxed) & (kMarkFree | kMarkOccupied));
  }
  void clear(std::int64_t i) { cells_[i].store(0, std::memory_order_relaxed); }

private:
  std::unique_ptr<std::atomic<std::uint8_t>[]> cells_;
  std::size_t capacity_ = 0;
  octomap::OcTreeKey lo_;
  std::size_t ex_ = 0, ey_ = 0, ez_ = 0;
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

private:
  std::unordered_map<std::int64_t, std::uint8_t> marks_;
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_BUILDER_VOXEL_MARKS_H
