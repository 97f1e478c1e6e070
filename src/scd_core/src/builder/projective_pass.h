/**
 * @file projective_pass.h
 * @brief Free voxels of a depth frame by projection instead of ray walks (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_PROJECTIVE_PASS_H
#define SCD_CORE_BUILDER_PROJECTIVE_PASS_H

#include <cstdint>
#include <memory>
#include <vector>

#include <octomap/OcTree.h>

#include "ray_caster.h"
#include "scd_core/builder/depth_frame.h"

namespace spatial_change_detection
{
namespace builder
{
/** What limits the free voxels of one frame. */
struct ProjectiveLimits
{
  octomap::OcTreeKey lo, hi;  ///< only voxels in this key box are visited (the frame's keys)
  const KeyBox* crop;         ///< if not null, only voxels inside it become free
  double max_range_m;         ///< < 0: unlimited; else voxel centres farther from the origin stay unknown
  double margin_m;            ///< a voxel is free if its centre's depth < the pixel's depth - margin_m
};

/**
 * Visits the frame's key box coarse to fine (octree nodes down to 8^3 bricks, in Morton order),
 * drops nodes outside the view, behind every depth in their image window, out of range or outside
 * the crop box, takes whole bricks as free when they lie in front of every depth in their window,
 * and tests the voxels of the rest one by one: a voxel is free if its centre lies in front of the
 * largest depth within its footprint around its centre's pixel (max-dilated depth images) by more
 * than margin_m, as some ray through that footprint then crosses it. Buffers are kept between frames.
 */
class ProjectivePass
{
public:
  ProjectivePass();
  ~ProjectivePass();
  /**
   * Appends updateCode(key, false) of every free voxel to *codes, ascending.
   * @param threads  bricks are tested on this many threads (the caller's is one)
   */
  void freeCodes(const DepthFrame& frame, const octomap::OcTree& tree, const ProjectiveLimits& limits, int threads,
                 std::vector<std::uint64_t>* codes);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_PROJECTIVE_PASS_H
