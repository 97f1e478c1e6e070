#include "builder_cases.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <iostream>
#include <sstream>
#include <thread>

#include "scd_core/builder/builder_params.h"
#include "scd_core/builder/fast_integrator.h"
#include "tree_agreement.h"

namespace sb = spatial_change_detection::builder;

namespace bench
{
namespace
{
double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0. : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

/** Times integrate(frame) on the first count frames, one after the other into one tree [ms]. */
std::vector<double> timeFrames(const std::vector<Frame>& frames, int count,
                               const std::function<void(const Frame&)>& integrate, const std::string& label)
{
  std::vector<double> ms;
  for (int i = 0; i < count && i < int(frames.size()); ++i)
  {
    const auto t0 = std::chrono::steady_clock::now();
    integrate(frames[i]);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    std::cerr << "\r  " << label << ": frame " << (i + 1) << "/" << count << "   " << std::flush;
  }
  std::cerr << "\n";
  return ms;
}

/** Ours on frames[0, count): per-frame times [ms] and mean stats; the tree in *tree. */
struct OursRun
{
  std::vector<double> ms;
  double rays = 0., free_updates = 0., occupied_updates = 0.;
  std::unique_ptr<octomap::OcTree> tree;
};

OursRun runOurs(const std::vector<Frame>& frames, int count, const sb::IntegratorConfig& c, const std::string& label)
{
  OursRun r;
  sb::FastIntegrator integrator(c);
  r.tree = integrator.makeTree();
  int n = 0;
  r.ms = timeFrames(frames, count, [&](const Frame& f) {
    const sb::IntegrationStats s = integrator.integrate(f.points, f.origin, *r.tree);
    r.rays += double(s.unique_endpoints);
    r.free_updates += double(s.free_updates);
    r.occupied_updates += double(s.occupied_updates);
    ++n;
  }, label);
  r.rays /= std::max(n, 1);
  r.free_updates /= std::max(n, 1);
  r.occupied_updates /= std::max(n, 1);
  return r;
}

std::unique_ptr<octomap::OcTree> runLib(const std::vector<Frame>& frames, int count, double res, bool discretize,
                                        double max_range, std::vector<double>* ms, const std::string& label)
{
  auto tree = std::make_unique<octomap::OcTree>(res);
  // Ours' sensor model (octomap_server's clamping 0.12/0.97, not OcTree's 0.1192/0.971), so the trees can be compared.
  sb::IntegratorConfig c;
  c.resolution_m = res;
  sb::FastIntegrator(c).applySensorModel(*tree);
  const auto t = timeFrames(frames, count, [&](const Frame& f) {
    tree->insertPointCloud(f.points, f.origin, max_range, false, discretize);
  }, label);
  if (ms)
    *ms = t;
  return tree;
}

std::string fmt(double v, int precision = 1)
{
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", precision, v);
  return b;
}
}  // namespace

Row runCase(const std::string& scene, const std::vector<Frame>& frames, int w, int h, double res, const CaseOptions& o,
            LibTrees* keep)
{
  Row r;
  r.scene = scene;
  r.width = w;
  r.height = h;
  r.resolution = res;
  for (const Frame& f : frames)
  {
    r.points += double(f.points.size()) / frames.size();
    double length = 0.;
    for (const octomap::point3d& p : f.points)
      length += (p - f.origin).norm();
    r.ray_m += length / std::max<std::size_t>(f.points.size(), 1) / frames.size();
  }
  const std::string tag = scene + " " + std::to_string(w) + "x" + std::to_string(h) + " @ " + fmt(res * 100, 0) + " cm";
  for (int threads : { 2, 1 })
  {
    sb::IntegratorConfig c;
    c.resolution_m = res;
    c.num_threads = threads;
    const OursRun run = runOurs(frames, o.frames, c, tag + " ours, " + std::to_string(threads) + " thread(s)");
    (threads == 2 ? r.ours2 : r.ours1) = median(run.ms);
    r.rays = run.rays;
  }
  for (bool discretize : { true, false })
  {
    std::vector<double> ms;
    auto tree = runLib(frames, o.plain_frames, res, discretize, -1., &ms,
                       tag + (discretize ? " insertPointCloud(discretize)" : " insertPointCloud (plain)"));
    (discretize ? r.discrete : r.plain) = median(ms);
    if (keep)
      (discretize ? keep->discrete : keep->plain) = std::move(tree);
  }
  return r;
}

std::string timingTable(const std::vector<Row>& rows, const CaseOptions& o, const std::string& real_note)
{
  std::ostringstream s;
  s << "# Octree builder: per-frame integration time\n\n"
    << "Frames integrated one after the other into one tree; medians over " << o.frames << " frames (ours) and "
    << o.plain_frames << " frames (liboctomap's `insertPointCloud`, plain and `discretize = true`, same run).\n"
    << "Ours = FastIntegrator (the same tree as `discretize = true`), no crop, unlimited range. Rays = distinct "
       "endpoint voxels (one ray each, as with `discretize`); ns/ray = ours per frame / rays; ray = mean "
       "sensor-to-point distance. Scenes: rack = sideways sweep in front of one rack (0.5-3.5 m); aisle = a pass "
       "along a rack row 3 m away with a wall at 4 m (0.5-5 m range). "
    << real_note << "\nMachine: " << std::thread::hardware_concurrency() << " cores, shared.\n\n"
    << "| scene | image | resolution | points/frame | rays/frame | ray [m] | ours 2 thr [ms] | ours 1 thr [ms] "
       "| ns/ray 2 thr | ns/ray 1 thr | discretize [ms] | plain [ms] | discretize / ours 2 thr | plain / ours 2 thr |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
    s << "| " << r.scene << " | " << r.width << "x" << r.height << " | " << fmt(r.resolution * 100, 0) << " cm | "
      << fmt(r.points, 0) << " | " << fmt(r.rays, 0) << " | " << fmt(r.ray_m, 2) << " | " << fmt(r.ours2) << " | "
      << fmt(r.ours1) << " | " << fmt(r.ours2 * 1e6 / r.rays, 0) << " | " << fmt(r.ours1 * 1e6 / r.rays, 0) << " | "
      << fmt(r.discrete) << " | " << fmt(r.plain) << " | " << fmt(r.discrete / r.ours2) << "x | "
      << fmt(r.plain / r.ours2) << "x |\n";
  s << "\nTargets (issue 13): rack 640x480 @ 2 cm <= 15 ms (2 threads), <= 20 ms (1 thread); aisle <= 33 ms; "
       ">= 10x over discretize, >= 40x over plain.\n";
  return s.str();
}

std::string rayCapSection(const std::vector<Frame>& aisle, const LibTrees& lib, const CaseOptions& o)
{
  octomap::point3d lo, hi;
  aisleRackBox(&lo, &hi);
  const sb::AxisBox searchable{ lo, hi };
  struct Variant
  {
    std::string name;
    sb::IntegratorConfig config;
  };
  std::vector<Variant> variants(3);
  variants[0].name = "none";
  variants[1].name = "crop = searchable box + " + fmt(sb::kDefaultCropMarginM, 2) + " m (crop_margin_m)";
  variants[1].config.crop = searchable.grown(sb::kDefaultCropMarginM);
  variants[2].name = "max_range 4.0 m";
  variants[2].config.sensor_model.max_range_m = 4.0;
  std::ostringstream s;
  s << "## Ray cap: aisle frames, 640x480 @ 2 cm\n\n"
    << "The searchable space is the rack row (" << fmt(hi.x() - lo.x(), 2) << " x " << fmt(hi.y() - lo.y(), 2) << " x "
    << fmt(hi.z() - lo.z(), 2) << " m). Trees compared voxel by voxel (max depth) inside it, built from the first "
    << o.plain_frames << " frames: differing = known in one only or log-odds not bit-equal; IoU of occupied / free "
       "cells vs liboctomap's plain `insertPointCloud` (no cap).\n\n"
    << "| cap | ours 2 thr [ms] | ours 1 thr [ms] | free updates/frame | occupied updates/frame | differing vs no cap "
       "| differing vs discretize | IoU occupied vs plain | IoU free vs plain |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  std::unique_ptr<octomap::OcTree> uncapped;
  for (Variant& v : variants)
  {
    v.config.resolution_m = 0.02;
    double ms[2];
    double free_updates = 0., occupied_updates = 0.;
    for (int threads : { 2, 1 })
    {
      v.config.num_threads = threads;
      const OursRun run = runOurs(aisle, o.frames, v.config, "ray cap '" + v.name + "', " + std::to_string(threads) + " thr");
      ms[threads - 1] = median(run.ms);
      free_updates = run.free_updates;
      occupied_updates = run.occupied_updates;
    }
    OursRun few = runOurs(aisle, o.plain_frames, v.config, "ray cap '" + v.name + "', tree");
    const Agreement vs_lib = compareInBox(*few.tree, *lib.discrete, lo, hi);
    const Agreement vs_plain = compareInBox(*few.tree, *lib.plain, lo, hi);
    const std::size_t vs_uncapped = uncapped ? compareInBox(*few.tree, *uncapped, lo, hi).differing : 0;
    if (!uncapped)
      uncapped = std::move(few.tree);
    s << "| " << v.name << " | " << fmt(ms[1]) << " | " << fmt(ms[0]) << " | " << fmt(free_updates, 0) << " | "
      << fmt(occupied_updates, 0) << " | " << vs_uncapped << " of " << vs_lib.voxels << " | " << vs_lib.differing
      << " | " << fmt(vs_plain.iou_occupied, 4) << " | " << fmt(vs_plain.iou_free, 4) << " |\n";
  }
  return s.str();
}

std::string profileLine(const std::vector<Frame>& frames, const sb::IntegratorConfig& c)
{
  sb::FastIntegrator integrator(c);
  auto tree = integrator.makeTree();
  std::vector<double> total, prep, cast, sort, update, cpu, prep_cpu, cast_cpu, sort_cpu, update_cpu;
  sb::IntegrationStats s;
  for (const Frame& f : frames)
  {
    const auto t0 = std::chrono::steady_clock::now();
    // Projective needs the image; the ray-cast profile stays on the points as the node's clouds are.
    s = c.scheme == sb::IntegrationScheme::kProjective ? integrator.integrate(f.view(), *tree)
                                                         : integrator.integrate(f.points, f.origin, *tree);
    total.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    prep.push_back(s.prepare_ms);
    cast.push_back(s.cast_ms);
    sort.push_back(s.sort_ms);
    update.push_back(s.update_ms);
    prep_cpu.push_back(s.prepare_cpu_ms);
    cast_cpu.push_back(s.cast_cpu_ms);
    sort_cpu.push_back(s.sort_cpu_ms);
    update_cpu.push_back(s.update_cpu_ms);
    cpu.push_back(s.prepare_cpu_ms + s.cast_cpu_ms + s.sort_cpu_ms + s.update_cpu_ms);
  }
  char b[600];
  std::snprintf(b, sizeof b,
                "@ %.3f m, %d thread(s), %zu frames: total %.1f ms (prepare %.1f, cast %.1f, sort %.1f, update %.1f); "
                "CPU %.1f ms (prepare %.1f, cast %.1f, sort %.1f, update %.1f); "
                "last frame: %zu rays, %zu free, %zu occupied updates; tree %zu nodes",
                c.resolution_m, c.num_threads, frames.size(), median(total), median(prep), median(cast), median(sort),
                median(update), median(cpu), median(prep_cpu), median(cast_cpu), median(sort_cpu), median(update_cpu),
                s.unique_endpoints, s.free_updates, s.occupied_updates, tree->size());
  return b;
}
}  // namespace bench
