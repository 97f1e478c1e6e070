// JSON report of the `detect` tool (format documented in the package README; keep it stable).
#ifndef SCD_CORE_RESULT_JSON_H
#define SCD_CORE_RESULT_JSON_H

#include <ostream>
#include <string>
#include <vector>

#include "scd_core/detection.h"

namespace spatial_change_detection
{
struct RunReport
{
  std::string mode;  ///< "octree" or "regions"
  std::string model_path, target_path, regions_path, searchable_path, frame_id;
  double resolution_m = 0.0;
  DetectionConfig config;
  double load_s = 0.0;            ///< reading the files [s]
  std::vector<double> cycles_s;   ///< total time of every repetition [s]
  std::vector<double> cycles_cpu_s;  ///< CPU time of every repetition, all threads [s]
  DetectionResult result;         ///< of the last repetition
};

/// Writes the report as one JSON object (UTF-8, keys in a fixed order).
void writeReportJson(const RunReport& report, std::ostream& out);

}  // namespace spatial_change_detection

#endif
