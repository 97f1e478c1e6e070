/**
 * @file detection.h
 * @brief The detector's entry points (SPEC §3): octree vs octree (mode 1) and regions vs octree
 *        (mode 2), with clustering and the volume filter. ROS-free.
 */
#ifndef SPATIAL_CHANGE_DETECTION_DETECTION_H
#define SPATIAL_CHANGE_DETECTION_DETECTION_H

#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "spatial_change_detection/bounding_box.h"
#include "spatial_change_detection/cell.h"
#include "spatial_change_detection/detection_config.h"
#include "spatial_change_detection/registration.h"

namespace spatial_change_detection
{
/// Same values as scd_msgs/Inconsistency.msg's EXCEEDING / MISSING.
enum class Kind
{
  Exceeding = 0,  ///< occupied in the target, free in the model
  Missing = 1     ///< occupied in the model, free in the target
};

std::string toString(Kind kind);

/// A box of the regions model; box.state() says whether it should be free or occupied.
struct Region
{
  std::string id;    ///< unique key, [a-zA-Z0-9_]+
  std::string name;  ///< free text
  BoundingBox box;
};

/// One reported inconsistency.
struct Cluster
{
  Kind kind = Kind::Exceeding;
  /// The inconsistent cells, sorted; empty for a missing region (mode 2 reports the region).
  std::vector<Cell> cells;
  double volume_m3 = 0.0;  ///< summed cell volume (mode 2 missing: the region's volume) [m^3]
  Vec3 center{ { 0, 0, 0 } };  ///< volume-weighted mean of the cell centres [m]
  Vec3 min{ { 0, 0, 0 } };     ///< axis-aligned bounds [m]
  Vec3 max{ { 0, 0, 0 } };
  /// Number of cells (mode 2 missing: the known target leaves found in the region).
  std::size_t cell_count = 0;
  std::string region_id;  ///< mode 2 only
  std::string region_name;
};

/// Wall-clock time of the parts of one cycle [s].
struct Timing
{
  double compare_s = 0.0;  ///< leaf selection and overlap counting
  double cluster_s = 0.0;  ///< clustering, statistics and volume filter
  double total_s = 0.0;
};

struct DetectionResult
{
  /// Empty on success; otherwise why nothing was computed (bad config, resolution mismatch, bad region).
  std::string error;
  /// Exceeding first, then missing; each by volume (largest first), then centre x, y, z.
  std::vector<Cluster> clusters;
  Timing timing;
  /// Octree mode with registration_max_shift_m > 0: the target-to-model estimate.
  Registration registration;
  bool ok() const { return error.empty(); }
};

/**
 * Mode 1. Occupied target cells whose overlapping known model leaves are occupied in a fraction
 * <= exceeding_ratio are exceeding; occupied model cells vs target leaves likewise are missing.
 * Cells with no known leaf on the other side are skipped. With a searchable box, leaves are cut
 * to it. Both trees must have the same resolution (error otherwise); empty trees give nothing.
 */
DetectionResult detectOctreeChanges(const octomap::OcTree& model, const octomap::OcTree& target,
                                    const DetectionConfig& config);

/**
 * Mode 2. For each region (cut to the searchable box if any), known = target leaves overlapping
 * it, occ = the occupied ones. Free region with occ/known > exceeding_ratio: its occupied cells
 * (cut to the region) are clustered and reported. Occupied region with occ/known < missing_ratio:
 * the region is reported missing. known == 0: no report. Error on an invalid region.
 */
DetectionResult detectRegionChanges(const std::vector<Region>& regions, const octomap::OcTree& target,
                                    const DetectionConfig& config);

/// @return empty if the region is usable, else why not (bad id, size <= 0 or non-finite, ...).
std::string validateRegion(const Region& region);

}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_DETECTION_H
