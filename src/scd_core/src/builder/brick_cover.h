/**
 * @file brick_cover.h
 * @brief Flags the mark grid's bricks that a scan's marks may lie in, so that the read-out
 *        skips the rest unread (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_BRICK_COVER_H
#define SCD_CORE_BUILDER_BRICK_COVER_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>
#include <octomap/octomap_types.h>

#include "voxel_marks.h"

namespace spatial_change_detection
{
namespace builder
{
namespace cover_detail
{
constexpr std::uint8_t kOnLine = 1;     // a sample of some centre line (or an endpoint) is in it
constexpr std::uint8_t kLineDone = 2;   // the centre line to this brick was walked
constexpr std::uint8_t kCovered = 4;    // kOnLine in it or in one of its 26 neighbours
constexpr unsigned kBrick = 1u << VoxelMarkGrid::kBrickBits;
}  // namespace cover_detail

/**
 * Sets kCovered on every brick of the grid that a ray from origin to some ray end, or an
 * endpoint mark (touched: grid indices), may have marked; drainMorton reads only those. Per
 * distinct end brick B, the segment from the origin to B's centre is sampled at most 2 voxels
 * apart on every axis and the samples' bricks flagged, as are the endpoints' bricks; then the
 * flags are dilated by one brick. Why that covers every voxel a ray marks: a ray ends within 4
 * voxels (per axis) of its end brick's centre, so at equal fraction of length it is within 4
 * voxels of the centre line, within 5 of a sample, and a voxel it marks (its cell, or one step
 * past at a floating-point tie) lies within 7 of a sample: less than a brick, so in a brick next
 * to the sample's. Several times cheaper than reading a scan's box, most of which no ray crosses.
 * @param origin_key  the sensor origin in continuous key coordinates (coord / resolution + 2^15)
 * @param end_key     end_key(ray): the ray's end voxel (inside the grid)
 * @param touched     the endpoint marks' grid indices
 */
template <class Rays, class EndKey>
void coverBricks(VoxelMarkGrid& grid, const double origin_key[3], const Rays& rays, const EndKey& end_key,
                 const std::vector<std::int64_t>& touched)
{
  using namespace cover_detail;
  std::uint8_t* flags = grid.brickFlags();
  const unsigned nb[3] = { grid.bricks(0), grid.bricks(1), grid.bricks(2) };
  const octomap::OcTreeKey& low = grid.low();
  const auto at = [&](unsigned x, unsigned y, unsigned z) { return (std::size_t(z) * nb[1] + y) * nb[0] + x; };
  for (const auto& ray : rays)
  {
    const octomap::OcTreeKey k = end_key(ray);
    unsigned eb[3];
    for (unsigned a = 0; a < 3; ++a)
      eb[a] = unsigned(k[a] - low[a]) >> VoxelMarkGrid::kBrickBits;
    std::uint8_t& end_flags = flags[at(eb[0], eb[1], eb[2])];
    if (end_flags & kLineDone)
      continue;
    end_flags |= kLineDone;
    // Both ends lie inside the grid's box, so every sample does: truncation is floor.
    double p[3], step[3], extent = 0.;
    for (unsigned a = 0; a < 3; ++a)
    {
      p[a] = origin_key[a] - double(low[a]);
      step[a] = (eb[a] + 0.5) * kBrick - p[a];
      extent = std::max(extent, std::fabs(step[a]));
    }
    const int samples = std::max(1, int(std::ceil(extent / 2.)));
    for (unsigned a = 0; a < 3; ++a)
      step[a] /= samples;
    for (int s = 0; s <= samples; ++s)
    {
      flags[at(std::min(unsigned(p[0]) / kBrick, nb[0] - 1), std::min(unsigned(p[1]) / kBrick, nb[1] - 1),
               std::min(unsigned(p[2]) / kBrick, nb[2] - 1))] |= kOnLine;
      for (unsigned a = 0; a < 3; ++a)
        p[a] += step[a];
    }
  }
  for (const std::int64_t i : touched)
  {
    const octomap::OcTreeKey k = grid.keyOf(i);
    flags[at(unsigned(k[0] - low[0]) >> VoxelMarkGrid::kBrickBits, unsigned(k[1] - low[1]) >> VoxelMarkGrid::kBrickBits,
             unsigned(k[2] - low[2]) >> VoxelMarkGrid::kBrickBits)] |= kOnLine;
  }
  // Dilation by one brick, one axis at a time: kOnLine spreads into kCovered (x), then kCovered
  // into itself along y and z, each pass reading the flags the pass before left.
  std::vector<std::uint8_t> before(flags, flags + std::size_t(nb[0]) * nb[1] * nb[2]);
  const unsigned step[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (unsigned a = 0; a < 3; ++a)
  {
    const std::uint8_t source = a == 0 ? kOnLine : kCovered;
    for (unsigned z = 0; z < nb[2]; ++z)
      for (unsigned y = 0; y < nb[1]; ++y)
        for (unsigned x = 0; x < nb[0]; ++x)
        {
          const unsigned c[3] = { x, y, z };
          bool on = before[at(x, y, z)] & source;
          if (c[a] > 0)
            on = on || (before[at(x - step[a][0], y - step[a][1], z - step[a][2])] & source);
          if (c[a] + 1 < nb[a])
            on = on || (before[at(x + step[a][0], y + step[a][1], z + step[a][2])] & source);
          if (on)
            flags[at(x, y, z)] |= kCovered;
        }
    std::copy(flags, flags + before.size(), before.begin());
  }
}

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_BRICK_COVER_H
