// The builder benchmark's projective section (issue 13): ms per frame of IntegrationScheme::kProjective
// beside the ray-cast scheme on the same depth frames, and IoU against liboctomap's discretized tree.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "builder_cases.h"
#include "scd_core/builder/fast_integrator.h"
#include "tree_agreement.h"

namespace sb = spatial_change_detection::builder;

namespace bench
{
namespace
{
double medianOf(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0. : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

/** Integrates frames[0, count) as depth frames into a new tree: per-frame times [ms]. */
std::vector<double> runDepth(const std::vector<Frame>& frames, int count, const sb::IntegratorConfig& c,
                             std::unique_ptr<octomap::OcTree>* tree_out = nullptr)
{
  sb::FastIntegrator integrator(c);
  auto tree = integrator.makeTree();
  std::vector<double> ms;
  for (int i = 0; i < count && i < int(frames.size()); ++i)
  {
    const auto t0 = std::chrono::steady_clock::now();
    integrator.integrate(frames[i].view(), *tree);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  if (tree_out)
    *tree_out = std::move(tree);
  return ms;
}

std::string fmt(double v, int precision = 1)
{
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", precision, v);
  return b;
}
}  // namespace

std::string projectiveSection(const std::vector<ProjectiveCase>& cases, const CaseOptions& o)
{
  std::ostringstream s;
  s << "## Projective integration (`integration_scheme: projective`), 640x480 @ 2 cm\n\n"
    << "The same depth frames through `FastIntegrator::integrate(DepthFrame)`: ray cast (the default, the tree of "
       "`discretize = true`; the image turned into points first) and projective (each voxel of the view projected "
       "into the image once; free if in front of the largest depth within its footprint, 0.7 voxel edges "
       "around its pixel, by more than half a voxel). Medians over "
    << o.frames << " frames. IoU of occupied / free max-depth voxels (whole trees) against liboctomap's "
       "`insertPointCloud(discretize = true)` tree of the first "
    << o.plain_frames << " frames; for scale, the free IoU of plain `insertPointCloud` (what octomap_server "
       "builds) against the same discretized tree. The real frame has no image (its PCD is unorganised): not "
       "measured.\n\n"
    << "| scene | crop | ray cast 2 thr [ms] | ray cast 1 thr [ms] | projective 2 thr [ms] | projective 1 thr [ms] "
       "| IoU occupied | IoU free | free in projective only | free in discretize only "
       "| IoU free plain vs discretize |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ProjectiveCase& pc : cases)
  {
    double ms[2][2];  // [scheme][threads - 1]
    std::unique_ptr<octomap::OcTree> tree;
    for (int scheme = 0; scheme < 2; ++scheme)
      for (int threads : { 2, 1 })
      {
        sb::IntegratorConfig c;
        c.resolution_m = 0.02;
        c.num_threads = threads;
        c.crop = pc.crop;
        c.scheme = scheme ? sb::IntegrationScheme::kProjective : sb::IntegrationScheme::kRayCast;
        std::cerr << "projective section: " << pc.scene << ", scheme " << scheme << ", " << threads << " thr\n";
        ms[scheme][threads - 1] = medianOf(runDepth(*pc.frames, o.frames, c));
        if (scheme == 1 && threads == 1)
          runDepth(*pc.frames, o.plain_frames, c, &tree);
      }
    const Agreement a = compareWhole(*tree, *pc.discrete), lib = compareWhole(*pc.plain, *pc.discrete);
    s << "| " << pc.scene << " | " << (pc.crop ? "searchable box + 0.15 m" : "none") << " | " << fmt(ms[0][1]) << " | "
      << fmt(ms[0][0]) << " | " << fmt(ms[1][1]) << " | " << fmt(ms[1][0]) << " | " << fmt(a.iou_occupied, 4) << " | "
      << fmt(a.iou_free, 4) << " | " << a.free_only_a << " | " << a.free_only_b << " | "
      << fmt(lib.iou_free, 4) << " |\n";
  }
  s << "\nTargets (issue 13): rack <= 15 ms (2 threads) / <= 20 ms (1 thread), aisle <= 33 ms; IoU >= 0.98 each.\n";
  return s.str();
}
std::string projectiveIouLine(const std::vector<Frame>& frames, int count, int threads)
{
  sb::IntegratorConfig c;
  c.resolution_m = 0.02;
  c.num_threads = threads;
  c.scheme = sb::IntegrationScheme::kProjective;
  std::unique_ptr<octomap::OcTree> tree;
  const double ms = medianOf(runDepth(frames, count, c, &tree));
  octomap::OcTree lib(0.02);
  sb::FastIntegrator(c).applySensorModel(lib);
  for (int i = 0; i < count && i < int(frames.size()); ++i)
    lib.insertPointCloud(frames[i].points, frames[i].origin, -1., false, true);
  const Agreement a = compareWhole(*tree, lib);
  return "projective " + fmt(ms) + " ms/frame; vs discretize over " + std::to_string(count) + " frames: IoU occupied " +
         fmt(a.iou_occupied, 4) + ", free " + fmt(a.iou_free, 4) + " (free in projective only " +
         std::to_string(a.free_only_a) + ", in discretize only " + std::to_string(a.free_only_b) + ")";
}
}  // namespace bench
