#include "detect_app.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <memory>
#include <utility>
#include <vector>

#include "result_json.h"
#include "scd_core/cell_export.h"
#include "scd_core/compact_octree.h"
#include "scd_core/octree_io.h"
#include "scd_core/regions_io.h"

namespace spatial_change_detection
{
namespace
{
using Clock = std::chrono::steady_clock;

struct Inputs
{
  std::unique_ptr<octomap::OcTree> model, target;
  /// Octree mode with `fast` and no registration: the trees as compact trees (model, target
  /// above stay null), a fifth of liboctomap's memory at the same result.
  std::unique_ptr<CompactOcTree> compact_model, compact_target;
  RegionSet regions;
};

bool loadTree(const std::string& path, std::unique_ptr<CompactOcTree>* tree, std::ostream& err)
{
  std::string error;
  *tree = readCompactOcTreeFile(path, &error);
  if (!*tree)
    err << "detect: " << error << "\n";
  return static_cast<bool>(*tree);
}

bool loadTree(const std::string& path, std::unique_ptr<octomap::OcTree>* tree, std::ostream& err)
{
  std::string error;
  *tree = readOcTreeFile(path, &error);
  if (!*tree)
    err << "detect: " << error << "\n";
  return static_cast<bool>(*tree);
}

/// The frame is whatever --frame and the YAML inputs name (octree files carry none); they must agree.
bool resolveFrame(const CliOptions& o, const std::string& regions_frame, const std::string& searchable_frame,
                  RunReport* report, std::ostream& err)
{
  const std::vector<std::pair<std::string, std::string>> named = {
    { "--frame", o.frame_id }, { "regions file", regions_frame }, { "searchable file", searchable_frame }
  };
  std::string frame, source;
  for (const auto& entry : named)
  {
    if (entry.second.empty())
      continue;
    if (!frame.empty() && entry.second != frame)
    {
      err << "detect: frame mismatch: " << source << " in '" << frame << "', " << entry.first << " in '"
          << entry.second << "' (inputs are not transformed)\n";
      return false;
    }
    frame = entry.second;
    source = entry.first;
  }
  report->frame_id = frame.empty() ? "world" : frame;
  return true;
}

bool loadInputs(const CliOptions& o, RunReport* report, Inputs* in, std::ostream& err)
{
  std::string searchable_frame;
  if (!o.searchable_path.empty())
  {
    SearchableBox box;
    std::string error;
    if (!loadSearchableFile(o.searchable_path, &box, &error))
    {
      err << "detect: " << error << "\n";
      return false;
    }
    report->config.searchable = box;
    searchable_frame = box.frame_id;
  }
  if (!o.regions_path.empty())
  {
    std::vector<std::string> errors;
    const bool ok = loadRegionsFile(o.regions_path, &in->regions, &errors);
    for (const std::string& e : errors)
      err << "detect: " << o.regions_path << ": " << e << "\n";
    if (!ok || !errors.empty())
      return false;  // offline runs are strict: a bad region would silently change the answer
  }
  if (!resolveFrame(o, in->regions.frame_id, searchable_frame, report, err))
    return false;
  if (!o.regions_path.empty())
    return loadTree(o.target_path.empty() ? o.model_path : o.target_path, &in->target, err);
  if (o.compact_trees && o.config.algorithm == Algorithm::Fast && !(o.config.registration_max_shift_m > 0.0))
    return loadTree(o.model_path, &in->compact_model, err) && loadTree(o.target_path, &in->compact_target, err);
  return loadTree(o.model_path, &in->model, err) && loadTree(o.target_path, &in->target, err);
}

bool writeExports(const CliOptions& o, const RunReport& report, std::ostream& err)
{
  if (o.export_paths.empty())
    return true;
  const std::vector<CellPoint> points = inconsistentCellPoints(report.result, report.resolution_m);
  for (const std::string& path : o.export_paths)
  {
    std::string error;
    if (!writeCellsFile(path, points, report.frame_id, &error))
    {
      err << "detect: " << error << "\n";
      return false;
    }
  }
  return true;
}

RunReport makeReport(const CliOptions& o)
{
  RunReport report;
  report.mode = o.regions_path.empty() ? "octree" : "regions";
  if (report.mode == "regions")
  {
    report.target_path = o.target_path.empty() ? o.model_path : o.target_path;
  }
  else
  {
    report.model_path = o.model_path;
    report.target_path = o.target_path;
  }
  report.regions_path = o.regions_path;
  report.searchable_path = o.searchable_path;
  report.config = o.config;
  return report;
}
}  // namespace

int runDetect(const CliOptions& o, std::ostream& err)
{
  RunReport report = makeReport(o);
  Inputs in;
  const Clock::time_point start = Clock::now();
  if (!loadInputs(o, &report, &in, err))
    return 1;
  report.load_s = std::chrono::duration<double>(Clock::now() - start).count();
  report.resolution_m = in.compact_target ? in.compact_target->getResolution() : in.target->getResolution();
  for (int i = 0; i < o.repeat; ++i)
  {
    // CPU time of all threads beside the wall time: on a shared machine the wall time also holds
    // the time other jobs took from us, the CPU time only our work.
    const std::clock_t cpu_start = std::clock();
    if (in.compact_model)
      report.result = detectOctreeChanges(*in.compact_model, *in.compact_target, report.config);
    else
      report.result = in.model ? detectOctreeChanges(*in.model, *in.target, report.config) :
                                 detectRegionChanges(in.regions.regions, *in.target, report.config);
    if (!report.result.ok())
    {
      err << "detect: " << report.result.error << "\n";
      return 1;
    }
    report.cycles_s.push_back(report.result.timing.total_s);
    report.cycles_cpu_s.push_back(static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
  }
  std::ofstream out(o.json_path);
  writeReportJson(report, out);
  if (!out)
  {
    err << "detect: cannot write '" << o.json_path << "'\n";
    return 1;
  }
  return writeExports(o, report, err) ? 0 : 1;
}

}  // namespace spatial_change_detection
