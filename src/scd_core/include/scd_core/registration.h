/**
 * @file registration.h
 * @brief Rigid alignment of the target octree onto the model before comparison (what a robot does
 *        with a new scan): point-to-plane ICP over the centres of occupied cells, then the target
 *        resampled on the model's grid. Removes the per-recording calibration offset that SPEC §3
 *        would otherwise report as a layer of exceeding + missing cells. ROS-free.
 */
#ifndef SCD_CORE_REGISTRATION_H
#define SCD_CORE_REGISTRATION_H

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/bounding_box.h"
#include "scd_core/cell.h"

namespace spatial_change_detection
{
/// x -> rotation * x + translation, rotation row-major.
struct RigidTransform
{
  std::array<double, 9> rotation{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  Vec3 translation{ { 0, 0, 0 } };

  Vec3 apply(const Vec3& p) const;
  RigidTransform inverse() const;
  /// this after other: x -> this(other(x)).
  RigidTransform compose(const RigidTransform& other) const;
  /// Roll, pitch, yaw (ZYX convention, as tf) [rad].
  Vec3 rpy() const;
};

/// What the registration found.
struct Registration
{
  bool applied = false;            ///< the target was resampled with `target_to_model`
  RigidTransform target_to_model;  ///< the estimate (identity when nothing was found)
  std::size_t correspondences = 0; ///< pairs used in the last iteration
  int iterations = 0;
  double rms_before_m = 0.0;  ///< RMS point-to-plane distance of the pairs, first / last iteration [m]
  double rms_after_m = 0.0;
  std::string note;           ///< why it was not applied (empty if applied)
};

/**
 * Estimates target_to_model by point-to-plane ICP (small-angle Gauss-Newton, <= 20 iterations)
 * on the centres of the occupied finest cells (under `rule`) inside `clip` (all if null), pairing
 * each target centre with the nearest model centre within 1.5 voxels (27-neighbourhood of its
 * voxel); a model centre's normal is the least-variance direction of its occupied neighbours.
 * On the voxel grid a surface shifted by a fraction f of a voxel moves a fraction f of its cells
 * by one voxel, so the mean pair offset is the shift: sub-voxel estimates from voxel centres.
 * Changed objects pair poorly (no partner within reach) and are mostly left out.
 * Not applied (identity, with a note) if fewer than 50 pairs, or if the estimate moves a point of
 * the clip box (or the target's bounds) by more than max_shift_m.
 */
Registration estimateRegistration(const octomap::OcTree& model, const octomap::OcTree& target, const BoundingBox* clip,
                                  const EvidenceRule& rule, double max_shift_m);

/**
 * The target resampled on its own grid through `target_to_model` (nearest neighbour: each finest
 * voxel of `region` takes the value of the target leaf its centre maps back into; unknown stays
 * unknown), pruned. Same resolution and occupancy parameters as the target.
 */
std::unique_ptr<octomap::OcTree> resampleTree(const octomap::OcTree& target, const RigidTransform& target_to_model,
                                              const BoundingBox& region);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_REGISTRATION_H
