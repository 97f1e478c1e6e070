// Why re-comparing near the changed boxes is exact: an exceeding cell is (a piece of) an occupied
// target leaf judged against the model alone, so only target leaves that changed can change it,
// and those lie inside the boxes; a missing cell is a model leaf judged against the target leaves
// on it and in its tolerance ring, so it can change only if it lies within the ring of a box.
// Each leaf overlapping a grown box is compared whole (cut to the searchable box only, as the full
// comparison cuts it), so the cells found are exactly the full comparison's there.
#include "scd_core/incremental_detection.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "scd_core/algorithm.h"
#include "scd_core/detection.h"
#include "scd_core/visibility.h"

#include "clusters.h"
#include "detection_steps.h"
#include "region_compare.h"

namespace spatial_change_detection
{
namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<Cell> outsideTolerance(const DetectionAlgorithm& algorithm, std::vector<Cell> cells,
                                   const octomap::OcTree& other, int ring)
{
  if (ring == 0 || cells.empty())
    return cells;
  const std::vector<bool> nearby = algorithm.occupiedNearby(cells, other, ring);
  std::vector<Cell> kept;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (!nearby[i])
      kept.push_back(cells[i]);
  return kept;
}

BoundingBox grown(const BoundingBox& box, double margin_m)
{
  const Vec3& size = box.size();
  return BoundingBox(box.center(), { { size[0] + 2 * margin_m, size[1] + 2 * margin_m, size[2] + 2 * margin_m } });
}

/// Drops the cells overlapping any of the boxes.
void removeNear(const std::vector<BoundingBox>& boxes, double resolution, std::vector<Cell>* cells)
{
  cells->erase(std::remove_if(cells->begin(), cells->end(),
                              [&](const Cell& cell) {
                                const BoundingBox box = cell.box(resolution);
                                return std::any_of(boxes.begin(), boxes.end(),
                                                   [&](const BoundingBox& b) { return box.overlaps(b); });
                              }),
               cells->end());
}

void sortUnique(std::vector<Cell>* cells)
{
  std::sort(cells->begin(), cells->end());
  cells->erase(std::unique(cells->begin(), cells->end()), cells->end());
}

std::string checkInputs(const octomap::OcTree& model, const octomap::OcTree& target, const DetectionConfig& config)
{
  const std::string error = config.validate();
  if (!error.empty())
    return error;
  return checkResolutions(model, target);
}
}  // namespace

DetectionResult IncrementalDetector::compareAll(const octomap::OcTree& model, const octomap::OcTree& target,
                                                const DetectionConfig& config)
{
  ready_ = false;
  if (config.registration_max_shift_m > 0.0)
    return detectOctreeChanges(model, target, config);  // a registered target is resampled whole
  const Clock::time_point start = Clock::now();
  DetectionResult result;
  result.error = checkInputs(model, target, config);
  if (!result.ok())
    return result;
  const auto algorithm = makeAlgorithm(Algorithm::Fast, config.num_threads);  // same cells as `thesis`
  const BoundingBox* clip = config.searchable ? &config.searchable->box : nullptr;
  std::vector<Cell> exceeding, missing;
  algorithm->ratioContradictedBoth(model, target, clip, evidenceRule(config), config.exceeding_ratio,
                                   config.missing_ratio, &exceeding, &missing);
  const int ring = toleranceVoxels(config.tolerance_m, target.getResolution());
  exceeding_ = outsideTolerance(*algorithm, std::move(exceeding), model, ring);
  missing_ = outsideTolerance(*algorithm, std::move(missing), target, ring);
  model_ = &model;
  ready_ = true;
  return finish(model, target, config, secondsSince(start));
}

DetectionResult IncrementalDetector::update(const octomap::OcTree& model, const octomap::OcTree& target,
                                            const DetectionConfig& config, const std::vector<BoundingBox>& changed_m,
                                            bool* incremental)
{
  if (incremental)
    *incremental = false;
  if (!ready_ || model_ != &model || config.registration_max_shift_m > 0.0)
    return compareAll(model, target, config);
  const Clock::time_point start = Clock::now();
  DetectionResult result;
  result.error = checkInputs(model, target, config);
  if (!result.ok())
  {
    ready_ = false;
    return result;
  }
  if (incremental)
    *incremental = true;
  const double resolution = target.getResolution();
  const int ring = toleranceVoxels(config.tolerance_m, resolution);
  const int exceeding_margin = margins_.exceeding_voxels >= 0 ? margins_.exceeding_voxels : 1;
  const int missing_margin = margins_.missing_voxels >= 0 ? margins_.missing_voxels : ring + 1;
  std::vector<BoundingBox> near_exceeding, near_missing;
  for (const BoundingBox& box : changed_m)
  {
    near_exceeding.push_back(grown(box, exceeding_margin * resolution));
    near_missing.push_back(grown(box, missing_margin * resolution));
  }
  removeNear(near_exceeding, resolution, &exceeding_);
  removeNear(near_missing, resolution, &missing_);
  const auto algorithm = makeAlgorithm(Algorithm::Fast, 1);
  const BoundingBox* clip = config.searchable ? &config.searchable->box : nullptr;
  const EvidenceRule rule = evidenceRule(config);
  for (std::size_t i = 0; i < changed_m.size(); ++i)
  {
    const std::vector<Cell> exceeding = outsideTolerance(
        *algorithm, ratioContradictedNear(target, model, clip, near_exceeding[i], rule, config.exceeding_ratio), model,
        ring);
    const std::vector<Cell> missing = outsideTolerance(
        *algorithm, ratioContradictedNear(model, target, clip, near_missing[i], rule, config.missing_ratio), target,
        ring);
    exceeding_.insert(exceeding_.end(), exceeding.begin(), exceeding.end());
    missing_.insert(missing_.end(), missing.begin(), missing.end());
  }
  sortUnique(&exceeding_);  // boxes may overlap, and cells of a leaf across a box edge come twice
  sortUnique(&missing_);
  return finish(model, target, config, secondsSince(start));
}

DetectionResult IncrementalDetector::finish(const octomap::OcTree& model, const octomap::OcTree& target,
                                            const DetectionConfig& config, double compare_s)
{
  const Clock::time_point cluster_start = Clock::now();
  DetectionResult result;
  const auto algorithm = makeAlgorithm(Algorithm::Fast, 1);
  std::vector<Cell> exceeding = exceeding_, missing = missing_;
  if (!config.viewpoints_m.empty())
  {
    // The line to a missing cell crosses the target anywhere: cheap per cell, so all of them.
    exceeding = visibleCells(std::move(exceeding), model, config.viewpoints_m, evidenceRule(config));
    missing = visibleCells(std::move(missing), target, config.viewpoints_m, evidenceRule(config));
  }
  clusterBothKinds(*algorithm, exceeding, missing, model, target, config, &result.clusters);
  sortClusters(&result.clusters);
  result.timing.compare_s = compare_s;
  result.timing.cluster_s = secondsSince(cluster_start);
  result.timing.total_s = compare_s + result.timing.cluster_s;
  return result;
}

}  // namespace spatial_change_detection
