/**
 * @file changed_bounds.h
 * @brief Where a tree changed between two publications, as a few key-aligned boxes: what the
 *        octree builder sends with each map so a detector re-compares only there. ROS-free.
 */
#ifndef SCD_CORE_BUILDER_CHANGED_BOUNDS_H
#define SCD_CORE_BUILDER_CHANGED_BOUNDS_H

#include <cstddef>
#include <vector>

#include <octomap/OcTree.h>
#include <octomap/Pointcloud.h>

#include "scd_core/builder/integrator_config.h"

namespace spatial_change_detection
{
namespace builder
{
/** Inclusive range of max-depth keys per axis. */
struct KeyBounds
{
  octomap::OcTreeKey lo, hi;

  bool contains(const KeyBounds& other) const;
  /** Voxels inside [voxels]. */
  double volume() const;
  static KeyBounds unite(const KeyBounds& a, const KeyBounds& b);
};

/**
 * Collects, over the scans integrated since the last take(), boxes that hold every leaf that
 * appeared, vanished or changed value (old or new tree): the voxels a scan can touch (the box of
 * its origin and its range-cut endpoints, cut to the crop box) grown to the leaves straddling that
 * box before and after the update (expanding a pruned leaf, or pruning into one, changes leaves
 * beyond the touched voxels). Cost per scan: one pass over the points and two walks over the
 * tree nodes on the box's surface; the tree is not modified.
 */
class ChangedBoundsTracker
{
public:
  /** @param max_boxes  more boxes than this are merged (the pair whose union adds least) */
  explicit ChangedBoundsTracker(std::size_t max_boxes = 8);

  /** Call right before FastIntegrator::integrate with the same arguments and config. */
  void beforeScan(const octomap::Pointcloud& points_world, const octomap::point3d& origin,
                  const IntegratorConfig& config, const octomap::OcTree& tree);
  /** Call right after it (also when it threw: then the whole tree counts as changed). */
  void afterScan(const octomap::OcTree& tree, bool integrated = true);
  /** Anything else changed the tree (reset, box clear, sensor model): the next take() is full. */
  void markAll() { all_ = true; }

  /** The boxes since the last take(); *all = true if they do not cover every change. Clears. */
  std::vector<KeyBounds> take(bool* all);

private:
  void add(const KeyBounds& box);

  std::size_t max_boxes_;
  std::vector<KeyBounds> boxes_;
  KeyBounds touched_{}, pending_{};
  bool pending_valid_ = false;
  bool all_ = false;
};

/** `box` widened to whole 8-voxel blocks, united with the leaves of `tree` straddling that. */
KeyBounds growToLeaves(const octomap::OcTree& tree, const KeyBounds& box);

/** The box's voxels in metres: from the lowest voxel's lower corner to the highest's upper [m]. */
AxisBox toMetres(const octomap::OcTree& tree, const KeyBounds& box);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_CHANGED_BOUNDS_H
