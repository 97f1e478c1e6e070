/**
 * @file types.h
 * @brief The detector's result types: Kind, Region, Cluster, DetectionResult. ROS-free.
 */
#ifndef SCD_CORE_TYPES_H
#define SCD_CORE_TYPES_H

#include <cstddef>
#include <string>
#include <vector>

#include "scd_core/bounding_box.h"
#include "scd_core/cell.h"
#include "scd_core/registration.h"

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

}  // namespace spatial_change_detection

#endif  // SCD_CORE_TYPES_H
