// Per-frame integration time of FastIntegrator vs liboctomap's insertPointCloud on the same
// synthetic rack frames, at 640x480 / 320x240 and 2 cm / 5 cm. Writes a Markdown table.
// Usage: bench_builder [--frames N] [--plain-frames M] [--out FILE]
//        bench_builder --profile WxH --resolution R [--frames N] [--threads T]
//          ours only on one case, with per-stage medians (for perf / callgrind runs)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <thread>
#include <string>
#include <vector>

#include "scd_core/builder/fast_integrator.h"
#include "synthetic_rack.h"

namespace sb = spatial_change_detection::builder;

namespace
{
struct Options
{
  int frames = 30, plain_frames = 5;
  std::string out;
  int profile_w = 0, profile_h = 0;  // > 0: profile mode
  double resolution = 0.02;
  int threads = 1;
};

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "--frames"))
      o.frames = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--plain-frames"))
      o.plain_frames = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--out"))
      o.out = argv[i + 1];
    else if (!std::strcmp(argv[i], "--profile"))
      std::sscanf(argv[i + 1], "%dx%d", &o.profile_w, &o.profile_h);
    else if (!std::strcmp(argv[i], "--resolution"))
      o.resolution = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads"))
      o.threads = std::max(1, std::atoi(argv[i + 1]));
  }
  return o;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/** Times integrate(frame) on each frame into one fresh tree [ms]. */
std::vector<double> timeFrames(const std::vector<bench::Frame>& frames, int count,
                               const std::function<void(const bench::Frame&)>& integrate, const std::string& label)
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

struct Row
{
  int width, height;
  double resolution, points, ours2, ours1, discrete, plain;
};

Row runCase(const std::vector<bench::Frame>& frames, int w, int h, double res, const Options& o)
{
  Row r{ w, h, res, 0, 0, 0, 0, 0 };
  for (const bench::Frame& f : frames)
    r.points += double(f.points.size()) / frames.size();
  const std::string tag = std::to_string(w) + "x" + std::to_string(h) + " @ " + std::to_string(int(res * 100)) + " cm";
  for (int threads : { 2, 1 })
  {
    sb::IntegratorConfig c;
    c.resolution_m = res;
    c.num_threads = threads;
    sb::FastIntegrator integrator(c);
    auto tree = integrator.makeTree();
    const auto ms = timeFrames(frames, o.frames, [&](const bench::Frame& f) { integrator.integrate(f.points, f.origin, *tree); },
                               tag + " ours, " + std::to_string(threads) + " thread(s)");
    (threads == 2 ? r.ours2 : r.ours1) = median(ms);
  }
  for (bool discretize : { true, false })
  {
    octomap::OcTree tree(res);
    const auto ms = timeFrames(frames, o.plain_frames,
                               [&](const bench::Frame& f) { tree.insertPointCloud(f.points, f.origin, -1., false, discretize); },
                               tag + (discretize ? " insertPointCloud(discretize)" : " insertPointCloud (plain)"));
    (discretize ? r.discrete : r.plain) = median(ms);
  }
  return r;
}

std::string table(const std::vector<Row>& rows, const Options& o)
{
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << "# Octree builder: per-frame integration time\n\n"
    << "Synthetic rack frames (sideways sweep, 0.5-3.5 m, axial noise), integrated one after the other into\n"
    << "one tree; medians over " << o.frames << " frames (ours) and " << o.plain_frames
    << " frames (liboctomap). Ours = FastIntegrator (same tree as insertPointCloud with\n"
    << "discretize = true). Ratio = plain insertPointCloud / ours (2 threads). Targets: 640x480 @ 2 cm\n"
    << "<= 33 ms; ratio >= 10 at 2 cm. Machine: " << std::thread::hardware_concurrency() << " cores.\n\n"
    << "| image | resolution | points/frame | ours 2 thr [ms] | ours 1 thr [ms] | insertPointCloud discretize [ms] "
       "| insertPointCloud plain [ms] | ratio plain/ours |\n"
    << "|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows)
    s << "| " << r.width << "x" << r.height << " | " << int(r.resolution * 100 + 0.5) << " cm | " << int(r.points)
      << " | " << r.ours2 << " | " << r.ours1 << " | " << r.discrete << " | " << r.plain << " | " << r.plain / r.ours2
      << "x |\n";
  return s.str();
}
}  // namespace

/** Ours only, one case: total and per-stage medians, and the work counts of the last frame. */
int profile(const Options& o)
{
  std::vector<bench::Frame> frames;
  for (int i = 0; i < o.frames; ++i)
    frames.push_back(bench::renderRackFrame(o.profile_w, o.profile_h, i, o.frames));
  sb::IntegratorConfig c;
  c.resolution_m = o.resolution;
  c.num_threads = o.threads;
  sb::FastIntegrator integrator(c);
  auto tree = integrator.makeTree();
  std::vector<double> total, prep, cast, sort, update;
  sb::IntegrationStats s;
  for (const bench::Frame& f : frames)
  {
    const auto t0 = std::chrono::steady_clock::now();
    s = integrator.integrate(f.points, f.origin, *tree);
    total.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    prep.push_back(s.prepare_ms);
    cast.push_back(s.cast_ms);
    sort.push_back(s.sort_ms);
    update.push_back(s.update_ms);
  }
  std::printf("%dx%d @ %.3f m, %d thread(s), %d frames: total %.1f ms (prepare %.1f, cast %.1f, sort %.1f, "
              "update %.1f); last frame: %zu rays, %zu free, %zu occupied updates; tree %zu nodes\n",
              o.profile_w, o.profile_h, o.resolution, o.threads, o.frames, median(total), median(prep), median(cast),
              median(sort), median(update), s.unique_endpoints, s.free_updates, s.occupied_updates, tree->size());
  return 0;
}

int main(int argc, char** argv)
{
  const Options o = parse(argc, argv);
  if (o.profile_w > 0)
    return profile(o);
  std::vector<Row> rows;
  for (auto wh : { std::make_pair(640, 480), std::make_pair(320, 240) })
  {
    std::vector<bench::Frame> frames;
    for (int i = 0; i < o.frames; ++i)
    {
      frames.push_back(bench::renderRackFrame(wh.first, wh.second, i, o.frames));
      std::cerr << "\rrendering " << wh.first << "x" << wh.second << " frame " << (i + 1) << "/" << o.frames << std::flush;
    }
    std::cerr << "\n";
    for (double res : { 0.02, 0.05 })
      rows.push_back(runCase(frames, wh.first, wh.second, res, o));
  }
  const std::string md = table(rows, o);
  std::cout << md;
  if (!o.out.empty())
    std::ofstream(o.out) << md;
  return 0;
}
