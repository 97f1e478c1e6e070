/**
 * @file fast_integrator.h
 * @brief Point cloud -> OctoMap integration with ray casting, several times faster than
 *        OcTree::insertPointCloud. ROS-free.
 *
 * Result: the same tree as `tree.insertPointCloud(cloud, origin, max_range, false, true)`
 * (discretize = true: one ray per endpoint voxel, cast to the voxel centre), which differs from
 * the plain call (discretize = false) only in the free cells of rays ending in the same voxel:
 * occupied cells are identical, free cells agree to a few percent (see test_fast_integrator.cpp).
 * Further documented differences:
 *  - non-finite points (NaN/inf) are skipped (liboctomap would produce garbage keys);
 *  - crop box: occupied updates only for endpoints inside the box, free updates for every voxel
 *    inside the box that any ray crosses, also rays from outside or ending outside. liboctomap's
 *    BBX mode instead drops every ray whose endpoint lies outside the box, so a camera outside the
 *    searchable space would never clear free space inside it (rays entering the box start their
 *    traversal at its face: the same voxels up to floating-point ties at voxel corners).
 * How it is fast: endpoints are discretised and deduplicated in a dense voxel grid, free keys are
 * deduplicated in the same grid (no hash sets), rays are cut to the crop box analytically, the
 * updates are read out of the grid already in Morton order (no sort), and the tree is updated in
 * one Morton-ordered descent instead of one root-to-leaf search per key. Points to keys, casting,
 * the read-out and the tree update each run on num_threads threads: the read-out on disjoint
 * blocks of the grid, the update on disjoint subtrees (the same tree as on one thread).
 */
#ifndef SCD_CORE_BUILDER_FAST_INTEGRATOR_H
#define SCD_CORE_BUILDER_FAST_INTEGRATOR_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <octomap/OcTree.h>
#include <octomap/Pointcloud.h>

#include "scd_core/builder/depth_frame.h"
#include "scd_core/builder/integrator_config.h"

namespace spatial_change_detection
{
namespace builder
{
/** What one integrate() call did. */
struct IntegrationStats
{
  std::size_t input_points = 0;     ///< points given
  std::size_t skipped_points = 0;   ///< non-finite or outside the tree's coordinate range
  std::size_t unique_endpoints = 0; ///< distinct endpoint voxels (one ray each, unless closer than the carve stop)
  std::size_t occupied_updates = 0; ///< voxels updated as hit
  std::size_t free_updates = 0;     ///< voxels updated as miss
  double prepare_ms = 0.;           ///< time spent discretising and deduplicating endpoints [ms]
  double cast_ms = 0.;              ///< time spent ray casting [ms]
  double sort_ms = 0.;              ///< time spent ordering the updates [ms]
  double update_ms = 0.;            ///< time spent updating the tree [ms]
  double prepare_cpu_ms = 0.;       ///< CPU time of the prepare stage, all threads [ms]
  double cast_cpu_ms = 0.;          ///< likewise of the cast [ms]
  double sort_cpu_ms = 0.;          ///< likewise of the ordering [ms]
  double update_cpu_ms = 0.;        ///< likewise of the tree update [ms]
};

/**
 * A voxel whose occupancy state changed in one integrate() call: it was unknown before, or its
 * occupied/free classification (OcTree::isNodeOccupied) flipped. octomap's change detection
 * (OcTree::enableChangeDetection) counts the same voxels.
 */
struct CellChange
{
  octomap::OcTreeKey key;  ///< the max-depth voxel
  bool occupied;           ///< its state after the update (false: free)
};

class VoxelMarkGrid;
struct ScanBuffers;
class ProjectivePass;
class ParallelUpdate;

/** Integrates point clouds into an OcTree. Not thread-safe; one instance per tree. */
class FastIntegrator
{
public:
  /** @throws std::invalid_argument if config.validate() does. */
  explicit FastIntegrator(const IntegratorConfig& config);
  ~FastIntegrator();
  FastIntegrator(const FastIntegrator&) = delete;
  FastIntegrator& operator=(const FastIntegrator&) = delete;

  /** @return a new empty tree with the configured resolution and sensor model. */
  std::unique_ptr<octomap::OcTree> makeTree() const;
  /** Sets the tree's hit/miss/clamping probabilities from the config. */
  void applySensorModel(octomap::OcTree& tree) const;
  /**
   * Replaces the sensor model for later scans (call applySensorModel on the tree too: hit, miss
   * and clamping live in the tree, max_range here). Values already in the tree are kept.
   * @throws std::invalid_argument (and keeps the old model) if the new one is invalid.
   */
  void setSensorModel(const SensorModelConfig& model);

  /**
   * Integrates one scan.
   * @param points_world  endpoints in the tree's frame [m]; non-finite points are skipped
   * @param origin        sensor origin in the same frame [m]
   * @param tree          must have the configured resolution; its own sensor model is used
   * @param changes       if not null, cleared and filled with the voxels whose state changed
   * @throws std::invalid_argument on a resolution mismatch or a non-finite origin.
   */
  IntegrationStats integrate(const octomap::Pointcloud& points_world, const octomap::point3d& origin,
                             octomap::OcTree& tree, std::vector<CellChange>* changes = nullptr);

  /**
   * Integrates one depth frame (an organised cloud). With config().scheme == kRayCast the same as
   * integrate() of the frame's points; with kProjective the endpoint voxels are occupied as there,
   * and the voxels of the view in front of their pixel's depth free (IntegrationScheme). The
   * timing fields: prepare = image to keys and occupied codes, cast = the projection pass,
   * sort = merging, update = the tree.
   * @throws std::invalid_argument as integrate(), or if frame.validate() does.
   */
  IntegrationStats integrate(const DepthFrame& frame, octomap::OcTree& tree,
                             std::vector<CellChange>* changes = nullptr);

  const IntegratorConfig& config() const { return config_; }

private:
  IntegratorConfig config_;
  std::unique_ptr<VoxelMarkGrid> grid_;   // reused between scans to avoid reallocating
  std::unique_ptr<ScanBuffers> buffers_;  // likewise: key lists, free lists, update codes
  std::unique_ptr<ProjectivePass> projective_;  // likewise, for depth frames
  std::unique_ptr<ParallelUpdate> update_;       // likewise, for the tree update
  octomap::Pointcloud frame_points_;             // a depth frame's points in the tree's frame
  std::vector<std::uint64_t> occupied_codes_, free_codes_, frame_codes_;
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_FAST_INTEGRATOR_H
