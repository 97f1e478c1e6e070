/**
 * @file incidence.h
 * @brief Was a missing cell looked at, or only grazed? Camera views of a live map and the
 *        head-on test on missing clusters. ROS-free.
 */
#ifndef SCD_CORE_INCIDENCE_H
#define SCD_CORE_INCIDENCE_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/bounding_box.h"
#include "scd_core/cell.h"
#include "scd_core/types.h"

namespace spatial_change_detection
{
/// One camera pose the target map was built from, in the map frame (REP 103 optical axes).
struct CameraView
{
  Vec3 position_m{ { 0, 0, 0 } };
  Vec3 forward{ { 0, 0, 1 } };  ///< optical z, unit
  Vec3 right{ { 1, 0, 0 } };    ///< optical x, unit
  Vec3 down{ { 0, 1, 0 } };     ///< optical y, unit
};

/// The camera's view frustum and the steepest incidence that still counts as looking at a surface.
struct HeadOnConfig
{
  double hfov_deg = 58.0;           ///< horizontal field of view [deg] (Xtion / Kinect v1)
  double vfov_deg = 45.0;           ///< vertical field of view [deg]
  double max_range_m = 3.5;         ///< farther cells are out of the sensor's range [m]
  double max_incidence_deg = 60.0;  ///< steeper views (angle to the surface normal) only graze [deg]
  /// "" if usable, else what is wrong.
  std::string validate() const;
};

/**
 * Camera views spaced apart: a pose closer than `spacing_m` to a kept one, with its optical axis
 * within `angle_deg`, adds nothing (a robot standing still must not grow the list).
 */
class CameraViewSet
{
public:
  CameraViewSet(double spacing_m = 0.02, double angle_deg = 5.0) : spacing_m_(spacing_m), angle_deg_(angle_deg) {}
  /// Keeps `view` unless a kept one is that close; returns whether it was kept.
  bool add(const CameraView& view);
  const std::vector<CameraView>& views() const { return views_; }
  void clear();

private:
  std::int64_t bucket(const Vec3& p) const;
  double spacing_m_, angle_deg_;
  std::vector<CameraView> views_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> buckets_;
};

/**
 * Outward normal (unit) of the surface through occupied `cell` of `tree`: the mean direction to
 * the free leaves (under `rule`) within two cells of it. False when no free neighbour is known.
 */
bool surfaceNormal(const octomap::OcTree& tree, const Cell& cell, const EvidenceRule& rule, Vec3* normal);

/**
 * Whether a camera of `views` looked at `cell` head-on: the cell in its frustum and range, the
 * view ray within max_incidence_deg of the `model` surface normal (a cell without a known normal
 * passes this part), and a line of sight in `target` (visibility.h).
 */
bool seenHeadOn(const Cell& cell, const octomap::OcTree& model, const octomap::OcTree& target,
                const std::vector<CameraView>& views, const HeadOnConfig& config, const EvidenceRule& rule);

/**
 * Drops the missing clusters (octree mode: those with cells) with fewer than `min_cells` cells
 * seen head-on. A free cell the cameras only grazed got its free claim from rays passing a
 * surface at a steep angle (the growing map of a live pass), not from looking at the place.
 * With no views nothing is dropped. Returns the number of clusters dropped.
 */
std::size_t dropGrazedMissing(std::vector<Cluster>* clusters, const octomap::OcTree& model,
                              const octomap::OcTree& target, const std::vector<CameraView>& views,
                              const HeadOnConfig& config, const EvidenceRule& rule, int min_cells);

/**
 * Drops the exceeding clusters (octree mode: those with cells) of which less than `min_fraction`
 * of the volume lies where the `model`'s free claim is firm: free model leaves with occupancy
 * probability <= firm_free_max_probability. Why: rays grazing a surface (the end face of a
 * shelf seen edge-on) leave a free claim barely below 0.5, a place the model looked at is
 * clamped near its lower bound; a live map that sees the surface then looks like a new object.
 * min_fraction 0 drops nothing. Returns the number of clusters dropped.
 */
std::size_t dropWeaklyFreeExceeding(std::vector<Cluster>* clusters, const octomap::OcTree& model,
                                    double firm_free_max_probability, double min_fraction);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_INCIDENCE_H
