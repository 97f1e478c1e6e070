/**
 * @file integrator_config.h
 * @brief Parameters of the octree integrator (sensor model, resolution, crop box). ROS-free.
 */
#ifndef SCD_CORE_BUILDER_INTEGRATOR_CONFIG_H
#define SCD_CORE_BUILDER_INTEGRATOR_CONFIG_H

#include <optional>
#include <string>

#include <octomap/octomap_types.h>

namespace spatial_change_detection
{
namespace builder
{
/** An axis-aligned box in the world frame, e.g. the searchable space. */
struct AxisBox
{
  octomap::point3d min;  ///< lower corner [m]
  octomap::point3d max;  ///< upper corner [m], each coordinate > min
  /** @return true if p lies inside or on the border of the box. */
  bool contains(const octomap::point3d& p) const;
  /** @throws std::invalid_argument unless every coordinate is finite and max > min per axis. */
  void validate() const;
  /** @return the box grown by margin_m [m] on every side. */
  AxisBox grown(double margin_m) const;
};

/**
 * OctoMap's log-odds sensor model (Hornung et al. 2013, eq. 2-3; dissertation eq. 3.2-3.4),
 * with octomap_server's defaults.
 */
struct SensorModelConfig
{
  double prob_hit = 0.7;     ///< P(occupied | endpoint in voxel), in (0.5, 1)
  double prob_miss = 0.4;    ///< P(occupied | ray passed through voxel), in (0, 0.5)
  double clamp_min = 0.12;   ///< lower clamping probability, in (0, clamp_max)
  double clamp_max = 0.97;   ///< upper clamping probability, in (clamp_min, 1)
  double max_range_m = -1.;  ///< rays are cut here; endpoints beyond are not occupied; < 0: unlimited
};

/** How a depth frame's free space is found. */
enum class IntegrationScheme
{
  kRayCast,    ///< one ray walk per endpoint voxel: the same tree as insertPointCloud(discretize = true)
  kProjective  ///< each voxel of the view projected into the depth image once (not bit-identical)
};

/** Everything the integrator needs to know; the defaults are octomap_server's. */
struct IntegratorConfig
{
  double resolution_m = 0.05;           ///< leaf edge length [m]
  SensorModelConfig sensor_model;       ///< hit/miss/clamping/max range
  std::optional<AxisBox> crop;          ///< only voxels inside are updated (the searchable space)
  int num_threads = 2;                  ///< threads of every stage of a scan (the same tree for any number), 1..16
  /**
   * [m] >= 0. Free-space carving of each ray ends this far before its endpoint (the endpoint
   * voxel's centre): the ray is cast to the point carve_stop_before_endpoint_m short of it, and
   * that point's voxel and everything beyond stay untouched by this ray. Keeps rays that end just
   * behind a surface (noise, grazing rays, dropouts on thin parts) from carving the surface's own
   * neighbourhood. 0 = liboctomap's insertPointCloud. Rays cut at max_range are not shortened.
   */
  double carve_stop_before_endpoint_m = 0.;
  /**
   * Used by integrate(DepthFrame) only; point clouds without their image are always ray cast.
   * kProjective marks a voxel free if its centre lies in front of the depths around its pixel
   * (its footprint) by more than half a voxel (plus carve_stop_before_endpoint_m), which costs one
   * projection per voxel of the view instead of ~15 ray crossings; IoU against the ray-cast tree
   * in bench/results/builder.md.
   */
  IntegrationScheme scheme = IntegrationScheme::kRayCast;

  /** @throws std::invalid_argument naming the first bad field and why. */
  void validate() const;
  /** @return a one-line human-readable summary (for logs). */
  std::string toString() const;
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_INTEGRATOR_CONFIG_H
