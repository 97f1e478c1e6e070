/**
 * @file tree_agreement.h
 * @brief How far two octrees agree voxel by voxel inside a box (builder benchmark).
 */
#ifndef SCD_CORE_BENCH_TREE_AGREEMENT_H
#define SCD_CORE_BENCH_TREE_AGREEMENT_H

#include <cstddef>

#include <octomap/OcTree.h>

namespace bench
{
/** Max-depth voxels of a box, compared between trees a and b (same resolution). */
struct Agreement
{
  std::size_t voxels = 0;     ///< max-depth voxels in the box
  std::size_t differing = 0;  ///< known in one only, or log-odds not bit-equal
  double iou_occupied = 1.;   ///< |occ a & occ b| / |occ a | occ b| (1 if both empty)
  double iou_free = 1.;       ///< the same for free voxels
  std::size_t free_only_a = 0, free_only_b = 0;  ///< compareWhole: free voxels in one tree only
};

/** Compares every max-depth voxel whose centre lies in [lo, hi] [m]. */
Agreement compareInBox(const octomap::OcTree& a, const octomap::OcTree& b, const octomap::point3d& lo,
                       const octomap::point3d& hi);
/** IoU of the occupied and of the free max-depth voxels of two whole trees (pruned leaves expanded). */
Agreement compareWhole(const octomap::OcTree& a, const octomap::OcTree& b);
}  // namespace bench

#endif  // SCD_CORE_BENCH_TREE_AGREEMENT_H
