// Command line of the offline `detect` tool (documented in the package README).
#ifndef SCD_CORE_CLI_OPTIONS_H
#define SCD_CORE_CLI_OPTIONS_H

#include <string>
#include <vector>

#include "scd_core/detection_config.h"

namespace spatial_change_detection
{
struct CliOptions
{
  std::string model_path;       ///< --model (octree mode: the reference)
  std::string target_path;      ///< --target
  std::string regions_path;     ///< --regions: regions mode
  std::string searchable_path;  ///< --searchable
  std::string json_path;        ///< --json (required)
  std::vector<std::string> export_paths;  ///< --export (repeatable): inconsistent cells as .ply or .pcd
  std::string frame_id;         ///< --frame: frame of the octree files ("" = from the YAML inputs, else world)
  int repeat = 1;               ///< --repeat: run N times, report the median time
  /// --trees compact|octomap: octree mode's trees as CompactOcTree (default; `fast` without
  /// registration only, else octomap is used) or liboctomap OcTree (same result, ~5x the memory)
  bool compact_trees = true;
  DetectionConfig config;
  bool help = false;
};

/**
 * Parses argv. Octree mode needs --model and --target; regions mode needs --regions and one
 * octree (--target, or --model). @return false and *error on a usage error.
 */
bool parseCliOptions(int argc, char** argv, CliOptions* options, std::string* error);

/// The usage text printed by --help and on usage errors.
std::string cliUsage();

}  // namespace spatial_change_detection

#endif
