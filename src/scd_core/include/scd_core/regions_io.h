/**
 * @file regions_io.h
 * @brief Loaders for the shared regions and searchable-space YAML files (formats in the
 *        package README). ROS-free (yaml-cpp).
 */
#ifndef SCD_CORE_REGIONS_IO_H
#define SCD_CORE_REGIONS_IO_H

#include <string>
#include <vector>

#include "scd_core/detection.h"
#include "scd_core/detection_config.h"

namespace spatial_change_detection
{
struct RegionSet
{
  std::string frame_id;  ///< "" if the file names none (callers take their fixed frame)
  std::vector<Region> regions;  ///< sorted by id
};

/**
 * Builds and validates one region from raw values (the node's rosparam reader uses it too).
 * @param center,size 3 values each [m]; size > 0  @param state "free" or "occupied"
 * @return false and *error if anything is missing or invalid.
 */
bool makeRegion(const std::string& id, const std::string& name, const std::vector<double>& center,
                const std::vector<double>& size, const std::string& state, Region* region, std::string* error);

/**
 * Parses regions YAML text ({frame_id, regions: {id: {name, center, size, state}}}).
 * Invalid regions are skipped, each with a message in *errors.
 * @return false (and errors) if the text is not YAML or has no `regions` map.
 */
bool parseRegionsYaml(const std::string& text, RegionSet* out, std::vector<std::string>* errors);
/// parseRegionsYaml on a file; false also if it cannot be read.
bool loadRegionsFile(const std::string& path, RegionSet* out, std::vector<std::string>* errors);

/// Parses searchable YAML text ({frame_id, min: [x,y,z], max: [x,y,z]}, min < max) [m];
/// out->frame_id is "" if the text names none.
bool parseSearchableYaml(const std::string& text, SearchableBox* out, std::string* error);
bool loadSearchableFile(const std::string& path, SearchableBox* out, std::string* error);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_REGIONS_IO_H
