// build_octree: bag (depth images or clouds + tf) -> .ot/.bt, offline, on the same integrator as
// octree_builder_node. Run with --help for the options.
#include <cstdio>
#include <cstdlib>
#include <unistd.h>
#include <iostream>
#include <stdexcept>
#include <string>

#include "bag_integration.h"
#include "scd_core/builder/builder_params.h"
#include "scd_core/octree_io.h"
#include "scd_core/builder/searchable_space.h"

namespace sb = spatial_change_detection::builder;

namespace
{
const char* kUsage =
    "usage: build_octree --bag X.bag --out X.ot|X.bt [options]\n"
    "  --resolution M      leaf size [m] (default 0.05, or the --config file's)\n"
    "  --searchable S.yaml searchable-space box: only voxels inside it (grown by --crop-margin) are built\n"
    "  --crop-margin M     build this far beyond the searchable box [m] (default 0.15; param crop_margin_m)\n"
    "  --config B.yaml     builder parameters (config/builder.yaml layout: sensor_model/*, ...)\n"
    "  --max-range M       cut rays at M metres (default unlimited)\n"
    "  --carve-stop M      end free-space carving M metres before each endpoint (default 0.04;\n"
    "                      0 = liboctomap; param carve_stop_before_endpoint_m)\n"
    "  --frame-id F        map frame (default world)\n"
    "  --depth-topic T     depth image topic (default /camera/depth_registered/image_raw)\n"
    "  --info-topic T      its camera_info (default /camera/depth_registered/camera_info)\n"
    "  --cloud-topic T     read sensor_msgs/PointCloud2 from T instead of depth images\n"
    "  --stride N          use every N-th depth pixel per row and column (default 1)\n"
    "  --threads N         ray-casting threads (default 2)\n";

struct Args
{
  sb::BagSourceOptions source;
  std::string out, config, searchable, resolution, max_range, threads, carve_stop, crop_margin;
};

Args parseArgs(int argc, char** argv)
{
  Args a;
  for (int i = 1; i < argc; ++i)
  {
    const std::string key = argv[i];
    if (key == "-h" || key == "--help")
      throw std::invalid_argument("");
    if (i + 1 >= argc)
      throw std::invalid_argument("missing value after " + key);
    const std::string v = argv[++i];
    if (key == "--bag") a.source.bag_path = v;
    else if (key == "--out") a.out = v;
    else if (key == "--config") a.config = v;
    else if (key == "--searchable") a.searchable = v;
    else if (key == "--resolution") a.resolution = v;
    else if (key == "--max-range") a.max_range = v;
    else if (key == "--threads") a.threads = v;
    else if (key == "--carve-stop") a.carve_stop = v;
    else if (key == "--crop-margin") a.crop_margin = v;
    else if (key == "--frame-id") a.source.frame_id = v;
    else if (key == "--depth-topic") a.source.depth_topic = v;
    else if (key == "--info-topic") a.source.info_topic = v;
    else if (key == "--cloud-topic") a.source.cloud_topic = v;
    else if (key == "--stride") a.source.stride = std::stoi(v);
    else throw std::invalid_argument("unknown option " + key);
  }
  if (a.source.bag_path.empty() || a.out.empty())
    throw std::invalid_argument("--bag and --out are required");
  return a;
}

sb::IntegratorConfig makeConfig(const Args& a)
{
  sb::BuilderNodeConfig node;  // the node's defaults
  if (!a.config.empty())
  {
    sb::YamlParamSource params(a.config);
    node = sb::readBuilderNodeConfig(params);
  }
  sb::IntegratorConfig c = node.integrator;
  const double crop_margin_m = a.crop_margin.empty() ? node.crop_margin_m : std::stod(a.crop_margin);
  if (!(crop_margin_m >= 0.0))
    throw std::invalid_argument("--crop-margin must be >= 0 [m]");
  if (!a.resolution.empty())
    c.resolution_m = std::stod(a.resolution);
  if (!a.max_range.empty())
    c.sensor_model.max_range_m = std::stod(a.max_range);
  if (!a.threads.empty())
    c.num_threads = std::stoi(a.threads);
  if (!a.carve_stop.empty())
    c.carve_stop_before_endpoint_m = std::stod(a.carve_stop);
  if (!a.searchable.empty())
  {
    c.crop = sb::loadSearchableCropBox(a.searchable, a.source.frame_id).grown(crop_margin_m);
  }
  c.validate();
  return c;
}

void drawProgress(std::size_t done, std::size_t total)
{
  const int percent = total ? int(100 * done / total) : 100;
  static const bool terminal = isatty(fileno(stderr));
  if (!terminal)
  {
    // A log file or CI output: one plain line per 10 %, no carriage returns piling up in one line.
    static int last_decile = -1;
    if (percent / 10 != last_decile || done == total)
    {
      last_decile = percent / 10;
      std::fprintf(stderr, "build_octree: %3d%% %zu/%zu messages\n", percent, done, total);
    }
    return;
  }
  const int width = 30, filled = total ? int(width * done / total) : width;
  std::fprintf(stderr, "\r[%s%s] %3d%% %zu/%zu messages", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), percent, done, total);
  if (done == total)
    std::fputc('\n', stderr);
}

int run(const Args& a)
{
  sb::FastIntegrator integrator(makeConfig(a));
  auto tree = integrator.makeTree();
  std::cerr << "build_octree: " << integrator.config().toString() << "\n";
  const sb::BagStats s = sb::integrateBag(a.source, integrator, *tree, drawProgress);
  std::cerr << "build_octree: " << s.integrated << " of " << s.frames << " frames integrated (" << s.no_tf
            << " without tf, " << s.no_info << " before camera_info, " << s.bad << " unreadable), "
            << (s.integrated ? s.integrate_ms / s.integrated : 0.) << " ms/frame; " << tree->size() << " nodes\n";
  if (s.integrated == 0)
    std::cerr << "build_octree: WARNING: nothing integrated - check the topics and the tf chain from '"
              << a.source.frame_id << "'\n";
  std::string error;
  if (!spatial_change_detection::writeOcTreeFile(*tree, a.out, &error))
    throw std::runtime_error(error);
  std::cerr << "build_octree: wrote " << a.out << "\n";
  return s.integrated ? 0 : 3;
}
}  // namespace

int main(int argc, char** argv)
{
  Args args;
  try
  {
    args = parseArgs(argc, argv);
  }
  catch (const std::exception& e)
  {
    std::cerr << (std::string(e.what()).empty() ? "" : std::string("build_octree: ") + e.what() + "\n") << kUsage;
    return 2;
  }
  try
  {
    return run(args);
  }
  catch (const std::exception& e)
  {
    std::cerr << "\nbuild_octree: ERROR: " << e.what() << "\n";
    return 1;
  }
}
