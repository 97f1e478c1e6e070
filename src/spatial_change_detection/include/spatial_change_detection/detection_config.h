/**
 * @file detection_config.h
 * @brief Parameters of one detection cycle (same names as detector_node's rosparams and
 *        cfg/Detector.cfg). ROS-free.
 */
#ifndef SPATIAL_CHANGE_DETECTION_DETECTION_CONFIG_H
#define SPATIAL_CHANGE_DETECTION_DETECTION_CONFIG_H

#include <optional>
#include <string>

#include "spatial_change_detection/bounding_box.h"

namespace spatial_change_detection
{
/// Which implementation runs; both give identical results.
enum class Algorithm
{
  Fast,   ///< key lookups and union-find over cells: near-linear (default)
  Thesis  ///< the dissertation as written: nested box iteration, quadratic flood fill
};

std::string toString(Algorithm algorithm);
/// "fast" / "thesis"; false for anything else.
bool parseAlgorithm(const std::string& text, Algorithm* algorithm);

/// The searchable space: only cells inside it are compared (SPEC §3), in frame_id.
struct SearchableBox
{
  std::string frame_id = "world";
  BoundingBox box;
};

struct DetectionConfig
{
  /// Octree mode: an occupied target cell is exceeding if occupied/known model leaves under it
  /// is <= this. Regions mode: a free region is exceeding if its occupied fraction is > this. [0..1]
  double exceeding_ratio = 0.0;
  /// Octree mode: an occupied model cell is missing if occupied/known target leaves under it is
  /// <= this. Regions mode: an occupied region is missing if its occupied fraction is < this
  /// (so 0 never reports a region missing). [0..1]
  double missing_ratio = 0.0;
  /// Clusters with less summed cell volume are dropped [m^3], >= 0.
  double volume_threshold_m3 = 0.001;
  /// Compare only inside this box; none = all space.
  std::optional<SearchableBox> searchable;
  Algorithm algorithm = Algorithm::Fast;

  /// @return empty if valid, else what is wrong (ratios outside [0, 1] or NaN, negative volume,
  ///         searchable box with min >= max or non-finite corners).
  std::string validate() const;
};

}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_DETECTION_CONFIG_H
