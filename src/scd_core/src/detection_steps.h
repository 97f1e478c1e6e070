#pragma once

// Steps that the full comparison (detection.cpp) and the incremental one
// (incremental_detection.cpp) take alike, so the two give the same clusters.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <octomap/octomap_utils.h>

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
  out->insert(out->end(), std::make_move_iterator(found.begin()), std::make_move_iterator(found.end()));
  const std::size_t first_missing = out->size();
  clusterAndFilter(algorithm, Kind::Missing, missing, resolution, config, out);
  if (!config.extent_center)
    return;
  // The support may sit in the band the tolerance ring vetoes: look that far down, plus one.
  const int steps = toleranceVoxels(config.tolerance_m, resolution) + 2;
  const GrowthRule growth{ octomap::logodds(config.occupied_min_probability),
                           octomap::logodds(config.free_max_probability),
                           toleranceVoxels(config.tolerance_m, resolution),
                           extentGrowthSteps(config.extent_growth_max_m, resolution) };
  std::vector<KeySet> touched(out->size() - first);
  for (std::size_t i = first; i < out->size(); ++i)
  {
    const bool is_missing = i >= first_missing;
    growExtent(&(*out)[i], is_missing ? model : target, is_missing ? target : model, growth, &touched[i - first]);
  }
  const std::size_t exceeding_count = first_missing - first;
  mergeTouchingPieces(out, first_missing, out->size(),
                      std::vector<KeySet>(touched.begin() + exceeding_count, touched.end()), resolution);
  touched.resize(exceeding_count);
  const std::size_t missing_begin = first_missing;
  const std::size_t before = out->size();
  mergeTouchingPieces(out, first, first_missing, touched, resolution);
  const std::size_t merged_missing = missing_begin - (before - out->size());
  for (std::size_t i = first; i < out->size(); ++i)
  {
    const bool is_missing = i >= merged_missing;
    setExtentCenter(&(*out)[i], resolution, is_missing ? &model : &target, is_missing ? &target : &model, steps);
  }
}

}  // namespace spatial_change_detection
