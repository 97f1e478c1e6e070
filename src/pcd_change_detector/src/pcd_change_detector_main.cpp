// Command-line front end of the prototype: reads two PCD files, writes one PCD per cluster and a
// JSON summary. Usage: see kUsage.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <pcl/io/pcd_io.h>

#include "pcd_change_detector/change_detector.h"

namespace pcd = pcd_change_detector;
namespace fs = std::filesystem;

namespace
{
const char* const kUsage =
    "usage: pcd_change_detector --model MODEL.pcd --target TARGET.pcd --out-dir DIR\n"
    "         [--json SUMMARY.json]          (default DIR/summary.json)\n"
    "         [--resolution-m 0.01]          octree leaf size [m]\n"
    "         [--ransac-iterations 100]      RANSAC plane iterations\n"
    "         [--plane-distance-m 0.01]      RANSAC inlier distance [m]\n"
    "         [--min-plane-fraction 0.3]     keep planes with >= this share of the difference\n"
    "         [--cluster-tolerance-m 0.1]    Euclidean cluster tolerance [m]\n"
    "         [--min-cluster-points 1000] [--max-cluster-points 25000]\n"
    "Writes DIR/cluster_NNN.pcd (one per exceeding cluster, largest first) and the summary.\n";

struct Options
{
  std::map<std::string, std::string> values;
  std::string get(const std::string& key, const std::string& fallback = "") const
  {
    auto it = values.find(key);
    return it == values.end() ? fallback : it->second;
  }
};

Options parse(int argc, char** argv)
{
  static const std::vector<std::string> known = {
    "model", "target", "out-dir", "json", "resolution-m", "ransac-iterations",
    "plane-distance-m", "min-plane-fraction", "cluster-tolerance-m", "min-cluster-points",
    "max-cluster-points"
  };
  Options options;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help")
      throw std::invalid_argument("");
    const std::string key = arg.rfind("--", 0) == 0 ? arg.substr(2) : "";
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw std::invalid_argument("unknown argument '" + arg + "'");
    if (i + 1 >= argc)
      throw std::invalid_argument("missing value after '" + arg + "'");
    options.values[key] = argv[++i];
  }
  for (const char* required : { "model", "target", "out-dir" })
    if (options.get(required).empty())
      throw std::invalid_argument(std::string("--") + required + " is required");
  return options;
}

pcd::Config configFrom(const Options& o)
{
  pcd::Config c;
  c.resolution_m = std::stod(o.get("resolution-m", std::to_string(c.resolution_m)));
  c.ransac_max_iterations = std::stoi(o.get("ransac-iterations", "100"));
  c.plane_distance_m = std::stod(o.get("plane-distance-m", std::to_string(c.plane_distance_m)));
  c.min_plane_fraction =
      std::stod(o.get("min-plane-fraction", std::to_string(c.min_plane_fraction)));
  c.cluster_tolerance_m =
      std::stod(o.get("cluster-tolerance-m", std::to_string(c.cluster_tolerance_m)));
  c.min_cluster_points = std::stoi(o.get("min-cluster-points", "1000"));
  c.max_cluster_points = std::stoi(o.get("max-cluster-points", "25000"));
  c.validate();
  return c;
}

pcd::Cloud load(const std::string& path)
{
  pcd::Cloud cloud;
  if (pcl::io::loadPCDFile<pcd::Point>(path, cloud) != 0)
    throw std::runtime_error("cannot read PCD file '" + path + "'");
  return cloud;
}

int run(const Options& options, const pcd::Config& config)
{
  const pcd::Cloud model = load(options.get("model"));
  const pcd::Cloud target = load(options.get("target"));
  const pcd::Result result = pcd::detectChanges(model, target, config);
  const fs::path out_dir = options.get("out-dir");
  fs::create_directories(out_dir);
  std::vector<std::string> files;
  for (std::size_t i = 0; i < result.clusters.size(); ++i)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "cluster_%03zu.pcd", i);
    const fs::path file = out_dir / name;
    pcl::io::savePCDFileBinary(file.string(), *result.clusters[i].points);
    files.push_back(file.string());
  }
  const std::string json_path = options.get("json", (out_dir / "summary.json").string());
  std::ofstream json(json_path);
  json << pcd::summaryJson(result, config, options.get("model"), options.get("target"), files);
  if (!json)
    throw std::runtime_error("cannot write '" + json_path + "'");
  std::cout << "pcd_change_detector: " << result.difference_points << " new points, "
            << result.plane_sizes.size() << " planes kept, " << result.clusters.size()
            << " clusters -> " << json_path << std::endl;
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  Options options;
  pcd::Config config;
  try
  {
    options = parse(argc, argv);
    config = configFrom(options);
  }
  catch (const std::exception& e)
  {
    std::cerr << (e.what()[0] ? std::string("error: ") + e.what() + "\n" : "") << kUsage;
    return 2;
  }
  try
  {
    return run(options, config);
  }
  catch (const std::exception& e)
  {
    std::cerr << "pcd_change_detector: error: " << e.what() << std::endl;
    return 1;
  }
}
