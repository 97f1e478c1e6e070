#pragma once

// Steps that the full comparison (detection.cpp) and the incremental one
// (incremental_detection.cpp) take alike, so the two give the same clusters.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <octomap/octomap_utils.h>

#include "cluster_growth.h"
#include "clusters.h"
#include "extent_growth.h"
#include "firm_free.h"
#include "piece_merge.h"
#include "scd_core/algorithm.h"
#include "scd_core/detection_config.h"

namespace spatial_change_detection
{
/// "" if both trees have one resolution, else the error text.
template <class Tree>
std::string checkResolutions(const Tree& model, const Tree& target)
{
  const double a = model.getResolution(), b = target.getResolution();
  if (std::abs(a - b) <= 1e-9 * std::max(a, b))
    return "";
  std::ostringstream text;
  text << "resolution mismatch: model " << a << " m, target " << b
       << " m (both octrees must be built with the same resolution)";
  return text.str();
}

inline EvidenceRule evidenceRule(const DetectionConfig& config)
{
  return EvidenceRule::fromProbabilities(config.free_max_probability, config.occupied_min_probability);
}

/// tolerance_m in whole voxels, rounded up (a tolerance a hair above a voxel multiple from
/// decimal rounding, e.g. 0.06 / 0.02, stays that multiple).
inline int toleranceVoxels(double tolerance_m, double resolution)
{
  return static_cast<int>(std::ceil(tolerance_m / resolution - 1e-6));
}

/// Grows the extent of the clusters [begin, end) of *out (one kind, standing in `own`) and
/// joins those whose growth reached each other's cells (extent_growth.h, piece_merge.h).
template <class Tree>
void growAndJoin(std::vector<Cluster>* out, std::size_t begin, std::size_t end, const Tree& own, const Tree& other,
                 const GrowthRule& growth, double resolution)
{
  if (growth.max_steps <= 0)
    return;
  const KeyOwners owners = cellOwners(*out, begin, end);
  std::vector<KeySet> touched(end - begin);
  // Each cluster's growth reads the trees and the owners and writes only its own cluster and
  // touched set, so the clusters are shared out over two threads (as the comparison's walks
  // are): on the 64-rack bench the growth was a fifth of the cycle.
  std::atomic<std::size_t> next{ begin };
  auto work = [&]() {
    for (std::size_t i = next++; i < end; i = next++)
      growExtent(&(*out)[i], own, other, growth, owners, i - begin, &touched[i - begin]);
  };
  if (end - begin >= 2)
  {
    std::thread helper(work);
    work();
    helper.join();
  }
  else
    work();
  mergeTouchingPieces(out, begin, end, owners, touched, resolution);
}

/**
 * Clusters the exceeding, then the missing cells (clusterAndFilter) and appends them to out; drops
 * the exceeding clusters where the model's free claim is weak (exceeding_firm_free_min_fraction);
 * with extent_center, sets each new cluster's centre from the trees (an exceeding cluster stands
 * in the target, a missing one in the model).
 */
template <class Tree>
void clusterBothKinds(const DetectionAlgorithm& algorithm, const std::vector<Cell>& exceeding,
                      const std::vector<Cell>& missing, const Tree& model, const Tree& target,
                      const DetectionConfig& config, std::vector<Cluster>* out)
{
  const double resolution = target.getResolution();
  const std::size_t first = out->size();
  std::vector<Cluster> found;
  clusterAndFilter(algorithm, Kind::Exceeding, exceeding, resolution, config, &found);
  dropWeaklyFreeExceedingIn(&found, model, config.model_firm_free_max_probability,
                            config.exceeding_firm_free_min_fraction);
  // Grown after the filters: only what passed them as a change is continued.
  const int unseen_steps = toleranceVoxels(config.unseen_growth_m, resolution);
  const BoundingBox* clip = config.searchable ? &config.searchable->box : nullptr;
  growIntoUnseen(&found, 0, target, model, evidenceRule(config), unseen_steps, clip);
  out->insert(out->end(), std::make_move_iterator(found.begin()), std::make_move_iterator(found.end()));
  const std::size_t first_missing = out->size();
  clusterAndFilter(algorithm, Kind::Missing, missing, resolution, config, out);
  growIntoUnseen(out, first_missing, model, target, evidenceRule(config), unseen_steps, clip);
  if (!config.extent_center)
    return;
  // The support may sit in the band the tolerance ring vetoes: look that far down, plus one.
  const int steps = toleranceVoxels(config.tolerance_m, resolution) + 2;
  const GrowthRule growth{ octomap::logodds(config.occupied_min_probability),
                           extentGrowthSteps(config.extent_growth_max_m, resolution) };
  // Missing first: joining exceeding pieces then shifts the missing ones, never the reverse.
  growAndJoin(out, first_missing, out->size(), model, target, growth, resolution);
  const std::size_t before = out->size();
  growAndJoin(out, first, first_missing, target, model, growth, resolution);
  const std::size_t merged_missing = first_missing - (before - out->size());
  for (std::size_t i = first; i < out->size(); ++i)
  {
    const bool is_missing = i >= merged_missing;
    setExtentCenter(&(*out)[i], resolution, is_missing ? &model : &target, is_missing ? &target : &model, steps);
  }
}

}  // namespace spatial_change_detection
