#include "scd_core/detection.h"
#include "scd_core/visibility.h"

#include <cctype>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "clusters.h"
#include "detection_steps.h"
#include "compact_compare.h"

namespace spatial_change_detection
{
namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The tree-specific steps of compareTrees: DetectionAlgorithm's on liboctomap trees, the fast
// walks on compact ones (detectOctreeChanges(CompactOcTree) accepts only `fast`).
std::vector<bool> occupiedNearbyIn(const DetectionAlgorithm& algorithm, const std::vector<Cell>& cells,
                                   const octomap::OcTree& other, int ring)
{
  return algorithm.occupiedNearby(cells, other, ring);
}

std::vector<bool> occupiedNearbyIn(const DetectionAlgorithm& /*fast*/, const std::vector<Cell>& cells,
                                   const CompactOcTree& other, int ring)
{
  return compactOccupiedNearby(cells, other, ring);
}

void ratioContradictedBothIn(const DetectionAlgorithm& algorithm, const octomap::OcTree& model,
                             const octomap::OcTree& target, const BoundingBox* clip, const DetectionConfig& config,
                             std::vector<Cell>* exceeding, std::vector<Cell>* missing)
{
  algorithm.ratioContradictedBoth(model, target, clip, evidenceRule(config), config.exceeding_ratio,
                                  config.missing_ratio, exceeding, missing);
}

void ratioContradictedBothIn(const DetectionAlgorithm& /*fast*/, const CompactOcTree& model,
                             const CompactOcTree& target, const BoundingBox* clip, const DetectionConfig& config,
                             std::vector<Cell>* exceeding, std::vector<Cell>* missing)
{
  compactRatioContradictedBoth(model, target, clip, evidenceRule(config), config.exceeding_ratio,
                               config.missing_ratio, config.num_threads, exceeding, missing);
}

/// The cells of `inconsistent` (occupied cells of one tree that the ratio test flags against
/// `other`) with no occupied leaf of `other` within the tolerance ring.
template <class Tree>
std::vector<Cell> outsideTolerance(const DetectionAlgorithm& algorithm, std::vector<Cell> inconsistent,
                                   const Tree& other, const DetectionConfig& config)
{
  // The ring only for the few cells the ratio test flags (most occupied cells agree).
  const int ring = toleranceVoxels(config.tolerance_m, other.getResolution());
  if (ring == 0)
    return inconsistent;
  const std::vector<bool> nearby = occupiedNearbyIn(algorithm, inconsistent, other, ring);
  std::vector<Cell> kept;
  for (std::size_t i = 0; i < inconsistent.size(); ++i)
    if (!nearby[i])
      kept.push_back(inconsistent[i]);
  return kept;
}

/// Where the registered target is resampled: the searchable box (or the target's bounds) grown
/// by the tolerance ring, the largest accepted shift and two voxels, so every lookup the
/// comparison makes around the compared space still finds the target's leaves.
BoundingBox resampleRegion(const octomap::OcTree& target, const BoundingBox* clip, const DetectionConfig& config)
{
  BoundingBox box;
  if (clip)
  {
    box = *clip;
  }
  else
  {
    double x0, y0, z0, x1, y1, z1;
    target.getMetricMin(x0, y0, z0);
    target.getMetricMax(x1, y1, z1);
    box = BoundingBox::fromMinMax({ { x0, y0, z0 } }, { { x1, y1, z1 } });
  }
  const double grow = 2.0 * (config.tolerance_m + config.registration_max_shift_m + 2.0 * target.getResolution());
  const Vec3& size = box.size();
  return BoundingBox(box.center(), { { size[0] + grow, size[1] + grow, size[2] + grow } });
}

/// The box shrunk by margin_m on every side; false if nothing is left.
bool shrinkBox(const BoundingBox& box, double margin_m, BoundingBox* out)
{
  Vec3 size = box.size();
  for (double& edge : size)
  {
    edge -= 2.0 * margin_m;
    if (!(edge > kGeometryEpsilonM))
      return false;
  }
  *out = BoundingBox(box.center(), size, box.state());
  return true;
}

Cluster regionCluster(const Region& region, const BoundingBox& box, std::size_t known)
{
  Cluster cluster;
  cluster.kind = Kind::Missing;
  cluster.volume_m3 = box.volume();
  cluster.center = box.center();
  cluster.min = box.min();
  cluster.max = box.max();
  cluster.cell_count = known;
  cluster.region_id = region.id;
  cluster.region_name = region.name;
  return cluster;
}

bool validId(const std::string& id)
{
  if (id.empty())
    return false;
  for (char c : id)
  {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      return false;
  }
  return true;
}
}  // namespace

std::vector<Cell> DetectionAlgorithm::ratioContradicted(const octomap::OcTree& tree, const octomap::OcTree& other,
                                                        const BoundingBox* clip, const EvidenceRule& rule,
                                                        double ratio) const
{
  const std::vector<Cell> occupied = occupiedCells(tree, clip, rule);
  const std::vector<OverlapCount> counts = countOverlaps(occupied, other, rule);
  std::vector<Cell> inconsistent;
  for (std::size_t i = 0; i < occupied.size(); ++i)
    if (contradicts(counts[i], ratio))
      inconsistent.push_back(occupied[i]);
  return inconsistent;
}

void DetectionAlgorithm::ratioContradictedBoth(const octomap::OcTree& model, const octomap::OcTree& target,
                                               const BoundingBox* clip, const EvidenceRule& rule,
                                               double exceeding_ratio, double missing_ratio,
                                               std::vector<Cell>* exceeding, std::vector<Cell>* missing) const
{
  *exceeding = ratioContradicted(target, model, clip, rule, exceeding_ratio);
  *missing = ratioContradicted(model, target, clip, rule, missing_ratio);
}

std::string toString(Kind kind)
{
  return kind == Kind::Missing ? "missing" : "exceeding";
}

std::string validateRegion(const Region& region)
{
  if (!validId(region.id))
    return "region id '" + region.id + "' must be non-empty and use only [a-zA-Z0-9_]";
  for (int i = 0; i < 3; ++i)
  {
    if (!std::isfinite(region.box.center()[i]))
      return "region '" + region.id + "': center must be finite";
    if (!std::isfinite(region.box.size()[i]) || !(region.box.size()[i] > 0.0))
      return "region '" + region.id + "': size must be finite and > 0 on every axis";
  }
  return "";
}

namespace
{
/// Registration's resampled target (liboctomap trees only: detectOctreeChanges(CompactOcTree)
/// refuses registration).
std::unique_ptr<octomap::OcTree> registeredTarget(const octomap::OcTree& model, const octomap::OcTree& target,
                                                  const BoundingBox* clip, const DetectionConfig& config,
                                                  DetectionResult* result)
{
  std::unique_ptr<octomap::OcTree> aligned;
  // Registered on the surroundings of the compared space too (shelves, posts just outside it).
  const BoundingBox region = resampleRegion(target, clip, config);
  result->registration =
      estimateRegistration(model, target, clip ? &region : nullptr, evidenceRule(config), config.registration_max_shift_m);
  if (result->registration.applied)
    aligned = resampleTree(target, result->registration.target_to_model, region);
  return aligned;
}

std::unique_ptr<CompactOcTree> registeredTarget(const CompactOcTree&, const CompactOcTree&, const BoundingBox*,
                                                const DetectionConfig&, DetectionResult*)
{
  return nullptr;  // not reached: refused before
}

/// detectOctreeChanges on either tree type.
template <class Tree>
DetectionResult compareTrees(const Tree& model, const Tree& target, const DetectionConfig& config)
{
  const Clock::time_point start = Clock::now();
  DetectionResult result;
  result.error = config.validate();
  if (result.error.empty())
    result.error = checkResolutions(model, target);
  if (!result.ok())
    return result;
  const auto algorithm = makeAlgorithm(config.algorithm, config.num_threads);
  const BoundingBox* clip = config.searchable ? &config.searchable->box : nullptr;
  // Registration is a shared pre-step: both algorithms compare the same (resampled) target.
  std::unique_ptr<Tree> aligned;
  if (config.registration_max_shift_m > 0.0)
    aligned = registeredTarget(model, target, clip, config, &result);
  const Tree& compared = aligned ? *aligned : target;
  // Occupied cells (cut to the searchable box) that the other tree contradicts: the ratio test
  // over the overlapping leaves, then no occupied leaf within the tolerance ring.
  std::vector<Cell> exceeding, missing;
  ratioContradictedBothIn(*algorithm, model, compared, clip, config, &exceeding, &missing);
  exceeding = outsideTolerance(*algorithm, std::move(exceeding), model, config);
  missing = outsideTolerance(*algorithm, std::move(missing), compared, config);
  if (!config.viewpoints_m.empty())
  {
    // Exceeding: the model calls the cell free; missing: the target does. Was it in view?
    exceeding = visibleCells(std::move(exceeding), model, config.viewpoints_m, evidenceRule(config));
    missing = visibleCells(std::move(missing), compared, config.viewpoints_m, evidenceRule(config));
  }
  result.timing.compare_s = secondsSince(start);

  const Clock::time_point cluster_start = Clock::now();
  clusterBothKinds(*algorithm, exceeding, missing, model, compared, config, &result.clusters);
  sortClusters(&result.clusters);
  result.timing.cluster_s = secondsSince(cluster_start);
  result.timing.total_s = secondsSince(start);
  return result;
}

}  // namespace

DetectionResult detectOctreeChanges(const octomap::OcTree& model, const octomap::OcTree& target,
                                    const DetectionConfig& config)
{
  return compareTrees(model, target, config);
}

DetectionResult detectOctreeChanges(const CompactOcTree& model, const CompactOcTree& target,
                                    const DetectionConfig& config)
{
  if (config.algorithm != Algorithm::Fast || config.registration_max_shift_m > 0.0)
  {
    DetectionResult result;
    result.error = "compact trees are compared by the fast algorithm without registration only "
                   "(thesis and registration_max_shift_m > 0 need octomap::OcTree)";
    return result;
  }
  return compareTrees(model, target, config);
}

DetectionResult detectRegionChanges(const std::vector<Region>& regions, const octomap::OcTree& target,
                                    const DetectionConfig& config)
{
  const Clock::time_point start = Clock::now();
  DetectionResult result;
  result.error = config.validate();
  for (std::size_t i = 0; i < regions.size() && result.ok(); ++i)
    result.error = validateRegion(regions[i]);
  if (!result.ok())
    return result;
  const auto algorithm = makeAlgorithm(config.algorithm, config.num_threads);
  // Each region is cut to the searchable box; a region wholly outside it is not checked. Its
  // inside is then shrunk by the tolerance: what lies that close to the region's boundary may be
  // a neighbour shifted by the calibration error (a region thinner than 2 tolerances is skipped).
  std::vector<const Region*> checked;
  std::vector<BoundingBox> boxes, insides;
  for (const Region& region : regions)
  {
    BoundingBox box = region.box, inside;
    if (config.searchable && !region.box.intersection(config.searchable->box, &box))
      continue;
    if (!shrinkBox(box, config.tolerance_m, &inside))
      continue;
    checked.push_back(&region);
    boxes.push_back(box);
    insides.push_back(inside);
  }
  const EvidenceRule rule = evidenceRule(config);
  const std::vector<OverlapCount> counts = algorithm->countInBoxes(insides, target, rule);
  result.timing.compare_s = secondsSince(start);

  const Clock::time_point cluster_start = Clock::now();
  const double resolution = target.getResolution();
  for (std::size_t i = 0; i < checked.size(); ++i)
  {
    const OverlapCount& count = counts[i];
    if (count.known == 0)
      continue;  // never observed: no evidence
    const double ratio = static_cast<double>(count.occupied) / count.known;
    const Region& region = *checked[i];
    if (region.box.state() == BoxState::Free && ratio > config.exceeding_ratio)
    {
      std::vector<Cluster> found;
      clusterAndFilter(*algorithm, Kind::Exceeding, occupiedCells(target, &insides[i], rule), resolution,
                       config, &found);
      for (Cluster& cluster : found)
      {
        // The support may sit below the band the shrink left out: look that far down, plus one.
        if (config.extent_center)
          setRegionExtentCenter(&cluster, resolution, target, boxes[i].min()[2],
                                toleranceVoxels(config.tolerance_m, resolution) + 2);
        cluster.region_id = region.id;
        cluster.region_name = region.name;
        result.clusters.push_back(std::move(cluster));
      }
    }
    else if (region.box.state() == BoxState::Occupied && ratio < config.missing_ratio &&
             boxes[i].volume() >= config.volume_threshold_m3)
    {
      result.clusters.push_back(regionCluster(region, boxes[i], count.known));
    }
  }
  sortClusters(&result.clusters);
  result.timing.cluster_s = secondsSince(cluster_start);
  result.timing.total_s = secondsSince(start);
  return result;
}

}  // namespace spatial_change_detection
