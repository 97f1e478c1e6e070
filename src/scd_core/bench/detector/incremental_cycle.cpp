// The incremental cycle on a benchmark pair: the detector has compared the model with itself (the
// map before the change), then the target arrives, differing by one changed box; the cycle is
// IncrementalDetector::update over that box, grown to the leaves straddling it in both trees (what
// the builder's ChangedBoundsTracker sends). Also the full comparison of the same pair, and whether
// both give the same clusters.
//   scd_bench_incremental MODEL.bt TARGET.bt X0 Y0 Z0 X1 Y1 Z1 [REPEAT]   box [m] -> JSON on stdout
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "scd_core/builder/changed_bounds.h"
#include "scd_core/detection.h"
#include "scd_core/incremental_detection.h"
#include "scd_core/octree_io.h"

namespace scd = spatial_change_detection;
namespace sb = spatial_change_detection::builder;

namespace
{
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

bool sameClusters(const scd::DetectionResult& a, const scd::DetectionResult& b)
{
  if (a.clusters.size() != b.clusters.size())
    return false;
  for (std::size_t i = 0; i < a.clusters.size(); ++i)
  {
    const scd::Cluster &p = a.clusters[i], &q = b.clusters[i];
    if (p.kind != q.kind || p.cells != q.cells || p.center != q.center || p.volume_m3 != q.volume_m3)
      return false;
  }
  return true;
}

/// The change box as the builder reports it: its voxels (one more each side), grown to the leaves
/// straddling it before (model) and after (target).
scd::BoundingBox changedBox(const octomap::OcTree& before, const octomap::OcTree& after, const double* lo,
                            const double* hi)
{
  const double res = before.getResolution();
  const sb::KeyBounds touched{ before.coordToKey(lo[0] - res, lo[1] - res, lo[2] - res),
                               before.coordToKey(hi[0] + res, hi[1] + res, hi[2] + res) };
  const sb::KeyBounds grown =
      sb::KeyBounds::unite(sb::growToLeaves(before, touched), sb::growToLeaves(after, touched));
  const sb::AxisBox m = sb::toMetres(after, grown);
  return scd::BoundingBox::fromMinMax({ { m.min.x(), m.min.y(), m.min.z() } }, { { m.max.x(), m.max.y(), m.max.z() } });
}
}  // namespace

int main(int argc, char** argv)
{
  if (argc != 9 && argc != 10)
  {
    std::cerr << "usage: scd_bench_incremental MODEL.bt TARGET.bt X0 Y0 Z0 X1 Y1 Z1 [REPEAT]\n";
    return 2;
  }
  std::string error;
  const auto model = scd::readOcTreeFile(argv[1], &error);
  const auto target = model ? scd::readOcTreeFile(argv[2], &error) : nullptr;
  if (!target)
  {
    std::cerr << error << "\n";
    return 1;
  }
  const double lo[3] = { std::stod(argv[3]), std::stod(argv[4]), std::stod(argv[5]) };
  const double hi[3] = { std::stod(argv[6]), std::stod(argv[7]), std::stod(argv[8]) };
  const int repeat = argc == 10 ? std::max(1, std::stoi(argv[9])) : 7;
  const scd::DetectionConfig config;  // the detect defaults
  const scd::BoundingBox box = changedBox(*model, *target, lo, hi);

  scd::IncrementalDetector detector;
  detector.compareAll(*model, *model, config);  // the map before the change: nothing inconsistent
  std::vector<double> incremental_s, full_s;
  scd::DetectionResult incremental, full;
  bool was_incremental = true;
  for (int i = 0; i < repeat; ++i)
  {
    // update() on the same target again redoes the same work: the box's leaves, the re-clustering.
    const Clock::time_point start = Clock::now();
    bool flag = false;
    incremental = detector.update(*model, *target, config, { box }, &flag);
    incremental_s.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    was_incremental = was_incremental && flag;
  }
  for (int i = 0; i < std::min(repeat, 3); ++i)
  {
    full = scd::detectOctreeChanges(*model, *target, config);
    full_s.push_back(full.timing.total_s);
  }
  const scd::Vec3 bmin = box.min(), bmax = box.max();
  std::printf("{\"incremental_s\": %.6f, \"full_s\": %.6f, \"incremental\": %s, \"same\": %s, \"clusters\": %zu, "
              "\"box_min\": [%.4f, %.4f, %.4f], \"box_max\": [%.4f, %.4f, %.4f], \"repeat\": %d}\n",
              median(incremental_s), median(full_s), was_incremental ? "true" : "false",
              incremental.ok() && full.ok() && sameClusters(incremental, full) ? "true" : "false",
              incremental.clusters.size(), bmin[0], bmin[1], bmin[2], bmax[0], bmax[1], bmax[2], repeat);
  return 0;
}
