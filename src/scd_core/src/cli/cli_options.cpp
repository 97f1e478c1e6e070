#include "cli_options.h"

#include <cstdio>
#include <cstdlib>
#include <map>

#include "scd_core/cell_export.h"

namespace spatial_change_detection
{
namespace
{
bool parseDouble(const std::string& text, double* value)
{
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0';
}

bool applyValue(const std::string& flag, const std::string& value, CliOptions* o, std::string* error)
{
  const std::map<std::string, std::string*> paths = {
    { "--model", &o->model_path },         { "--target", &o->target_path }, { "--regions", &o->regions_path },
    { "--searchable", &o->searchable_path }, { "--json", &o->json_path }, { "--frame", &o->frame_id },
  };
  const std::map<std::string, double*> numbers = {
    { "--exceeding-ratio", &o->config.exceeding_ratio },
    { "--missing-ratio", &o->config.missing_ratio },
    { "--volume-threshold", &o->config.volume_threshold_m3 },
    { "--tolerance", &o->config.tolerance_m },
    { "--free-max-probability", &o->config.free_max_probability },
    { "--occupied-min-probability", &o->config.occupied_min_probability },
    { "--registration-max-shift", &o->config.registration_max_shift_m },
    { "--exceeding-firm-free-min-fraction", &o->config.exceeding_firm_free_min_fraction },
    { "--model-firm-free-max-probability", &o->config.model_firm_free_max_probability },
    { "--min-extent", &o->config.min_extent_m },
    { "--min-width", &o->config.min_width_m },
    { "--extent-growth", &o->config.extent_growth_max_m },
    { "--unseen-growth", &o->config.unseen_growth_m },
  };
  if (paths.count(flag))
  {
    *paths.at(flag) = value;
    return true;
  }
  if (numbers.count(flag))
  {
    if (parseDouble(value, numbers.at(flag)))
      return true;
    *error = flag + " needs a number, got '" + value + "'";
    return false;
  }
  if (flag == "--export")
  {
    o->export_paths.push_back(value);
    if (isCellExportPath(value))
      return true;
    *error = "--export needs a .ply or .pcd file, got '" + value + "'";
    return false;
  }
  if (flag == "--semantics")
  {
    // Resets every detection parameter, so it must come before the flags that override some.
    if (value != "robust" && value != "spec")
    {
      *error = "--semantics must be robust or spec, got '" + value + "'";
      return false;
    }
    const Algorithm algorithm = o->config.algorithm;
    const int num_threads = o->config.num_threads;
    o->config = value == "spec" ? DetectionConfig::spec() : DetectionConfig();
    o->config.algorithm = algorithm;
    o->config.num_threads = num_threads;
    return true;
  }
  if (flag == "--center")
  {
    if (value != "extent" && value != "cells")
    {
      *error = "--center must be extent or cells, got '" + value + "'";
      return false;
    }
    o->config.extent_center = value == "extent";
    return true;
  }
  if (flag == "--min-cells")
  {
    o->config.min_cells = std::atoi(value.c_str());
    if (o->config.min_cells >= 0 && !value.empty() && value.find_first_not_of("0123456789") == std::string::npos)
      return true;
    *error = "--min-cells needs an integer >= 0, got '" + value + "'";
    return false;
  }
  if (flag == "--profile")
  {
    // Like --semantics, resets every detection parameter: give it before the flags that override.
    if (DetectionConfig::profile(value, &o->config))
      return true;
    *error = "--profile must be robot or fixed-camera, got '" + value + "'";
    return false;
  }
  if (flag == "--algorithm")
  {
    if (parseAlgorithm(value, &o->config.algorithm))
      return true;
    *error = "--algorithm must be fast or thesis, got '" + value + "'";
    return false;
  }
  if (flag == "--viewpoint")
  {
    Vec3 v;
    char tail = 0;
    if (std::sscanf(value.c_str(), "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &tail) == 3)
    {
      o->config.viewpoints_m.push_back(v);
      return true;
    }
    *error = "--viewpoint needs X,Y,Z in metres, got '" + value + "'";
    return false;
  }
  if (flag == "--threads")
  {
    o->config.num_threads = std::atoi(value.c_str());
    if (o->config.num_threads >= 1 && value.find_first_not_of("0123456789") == std::string::npos)
      return true;
    *error = "--threads needs an integer >= 1, got '" + value + "'";
    return false;
  }
  if (flag == "--trees")
  {
    o->compact_trees = value == "compact";
    if (value == "compact" || value == "octomap")
      return true;
    *error = "--trees needs compact or octomap, got '" + value + "'";
    return false;
  }
  if (flag == "--repeat")
  {
    o->repeat = std::atoi(value.c_str());
    if (o->repeat >= 1)
      return true;
    *error = "--repeat needs an integer >= 1";
    return false;
  }
  *error = "unknown option '" + flag + "'";
  return false;
}

bool checkModes(const CliOptions& o, std::string* error)
{
  if (o.json_path.empty())
    *error = "--json out.json is required";
  else if (o.frame_id.find_first_of(" \t\n") != std::string::npos)
    *error = "--frame needs a frame name without spaces, got '" + o.frame_id + "'";
  else if (o.regions_path.empty() && (o.model_path.empty() || o.target_path.empty()))
    *error = "octree mode needs --model and --target (or give --regions for regions mode)";
  else if (!o.regions_path.empty() && o.model_path.empty() == o.target_path.empty())
    *error = "regions mode compares one octree with the regions: give --target (or --model), not both";
  else
    return true;
  return false;
}
}  // namespace

bool parseCliOptions(int argc, char** argv, CliOptions* options, std::string* error)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string flag = argv[i];
    if (flag == "-h" || flag == "--help")
    {
      options->help = true;
      return true;
    }
    if (i + 1 >= argc)
    {
      *error = "option '" + flag + "' needs a value";
      return false;
    }
    if (!applyValue(flag, argv[++i], options, error))
      return false;
  }
  return checkModes(*options, error);
}

std::string cliUsage()
{
  return "usage: detect --model M.ot|.bt [--target T.ot|.bt] [--regions R.yaml] [--searchable S.yaml]\n"
         "              [--profile robot|fixed-camera] [--semantics robust|spec]\n"
         "              [--exceeding-ratio 0] [--missing-ratio 0.05]\n"
         "              [--min-extent 0.05] [--min-width 0.04] [--min-cells 10] [--volume-threshold 0]\n"
         "              [--unseen-growth 0.05]\n"
         "              [--tolerance 0.04] [--free-max-probability 0.45]\n"
         "              [--occupied-min-probability 0.6] [--registration-max-shift 0]\n"
         "              [--exceeding-firm-free-min-fraction 0.5] [--model-firm-free-max-probability 0.2]\n"
         "              [--viewpoint X,Y,Z ...]\n"
         "              [--center extent|cells] [--extent-growth 0.3] [--algorithm fast|thesis] [--threads 2]\n"
         "              [--repeat 1]\n"
         "              [--trees compact|octomap] [--frame FRAME] [--export cells.ply|cells.pcd ...] --json out.json\n"
         "Octree mode: --model and --target. Regions mode: --regions and one octree (--target or --model).\n"
         "Ratios and probabilities are fractions 0..1; --volume-threshold in m^3 (SPEC's summed cell\n"
         "volume, off by default); --min-extent (largest side), --min-width (second-largest side) in m and\n"
         "--min-cells (the object-sized filter); --tolerance in m.\n"
         "--unseen-growth in m: a cluster continues this far over surface the other tree has no evidence for\n"
         "(the builder's unknown band in front of each surface); 0 = off.\n"
         "--profile robot (default: recordings from a moving robot, tolerance 0.04) or fixed-camera (one\n"
         "static camera pose for both recordings: tolerance 0, no firm-free test).\n"
         "--exceeding-firm-free-min-fraction: an exceeding cluster needs this fraction of its volume firmly free in\n"
         "the model (probability <= --model-firm-free-max-probability), not only grazed by rays; 0 = off.\n"
         "--semantics spec first sets SPEC section 3 exactly (tolerance 0, no probability margins,\n"
         "ratios 0, no registration, cell-mean centres); --registration-max-shift in m (0 = none);\n"
         "--center: extent (middle of the object's extent, bottom at its support) or cells (SPEC mean).\n"
         "--extent-growth (m): with --center extent, how far the bounds may reach past the cells through\n"
         "voxels occupied in the cluster's own tree and not in the other, joining pieces it reaches\n"
         "(robot 0.3, fixed-camera 0; 0 = the cells' bounds).\n"
         "--viewpoint X,Y,Z (repeatable, m): where the sensor stood; a cell is inconsistent only if the\n"
         "tree that calls it free had a line of sight to it (a static camera: give its position).\n"
         "later flags override single values. --threads: of the comparison walk (same result for any).\n"
         "--repeat N reports the median cycle time.\n"
         "--trees: octree mode holds the trees compact (default; about a fifth of liboctomap's memory,\n"
         "same result; fast without registration only) or as liboctomap OcTrees (octomap).\n"
         "--frame: the frame of the octree files (they carry none); default: the frame_id of the\n"
         "regions/searchable YAML, else world; a YAML file in another frame is an error.\n"
         "--export (repeatable): every inconsistent cell centre with kind and cluster, ASCII PLY or PCD.\n"
         "Exit status: 0 done, 1 bad input (file, tree, regions, resolution), 2 usage error.\n";
}

}  // namespace spatial_change_detection
