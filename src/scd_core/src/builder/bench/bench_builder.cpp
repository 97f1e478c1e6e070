// Per-frame integration time of FastIntegrator vs liboctomap's insertPointCloud (plain and
// discretize = true, same run) on synthetic rack frames (640x480 / 320x240, 2 / 5 cm), a far
// aisle frame and a real Kinect frame; then what capping the rays at the searchable box or at a
// max range changes (time, and the tree inside the box). Writes a Markdown report.
// Usage: bench_builder [--frames N] [--plain-frames M] [--out FILE]
//          [--real-pcd XYZ.pcd --real-name NAME | --real-absent WHY]
//        bench_builder --profile WxH --resolution R [--scene rack|aisle|real] [--frames N] [--threads T]
//          [--scheme raycast|projective] [--projective-iou 1]
//          ours only on one case, with per-stage medians (for perf / callgrind runs)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "builder_cases.h"
#include "pcd_xyz.h"
#include "synthetic_rack.h"

namespace sb = spatial_change_detection::builder;
using namespace bench;

namespace
{
struct Options
{
  CaseOptions run;
  std::string out, real_pcd, real_name, real_absent, scene = "rack";
  int profile_w = 0, profile_h = 0;  // > 0: profile mode
  double resolution = 0.02;
  int threads = 1;
  bool projective = false;  // --scheme projective: the frames' images through integrate(DepthFrame)
  bool iou_only = false;    // --projective-iou 1 (with --profile WxH): projective vs discretize
};

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string key = argv[i], v = argv[i + 1];
    if (key == "--frames")
      o.run.frames = std::max(1, std::atoi(v.c_str()));
    else if (key == "--plain-frames")
      o.run.plain_frames = std::max(1, std::atoi(v.c_str()));
    else if (key == "--out")
      o.out = v;
    else if (key == "--real-pcd")
      o.real_pcd = v;
    else if (key == "--real-name")
      o.real_name = v;
    else if (key == "--real-absent")
      o.real_absent = v;
    else if (key == "--scene")
      o.scene = v;
    else if (key == "--profile")
      std::sscanf(v.c_str(), "%dx%d", &o.profile_w, &o.profile_h);
    else if (key == "--resolution")
      o.resolution = std::atof(v.c_str());
    else if (key == "--projective-iou")
      o.iou_only = v == "1";
    else if (key == "--scheme")
      o.projective = v == "projective";
    else if (key == "--threads")
      o.threads = std::max(1, std::atoi(v.c_str()));
    else
    {
      std::cerr << "bench_builder: unknown option " << key << "\n";
      std::exit(2);
    }
  }
  return o;
}

std::vector<Frame> realFrames(const std::string& path, int n)
{
  Frame f;
  f.points = readXyzPcd(path);
  f.origin = octomap::point3d(0, 0, 0);  // mOSD: camera optical frame, sensor at the origin
  return std::vector<Frame>(std::size_t(n), f);
}

std::vector<Frame> frames(const std::string& scene, int w, int h, int n, const std::string& real_pcd)
{
  if (scene == "real")
    return realFrames(real_pcd, n);
  std::vector<Frame> out;
  for (int i = 0; i < n; ++i)
  {
    out.push_back(scene == "aisle" ? renderAisleFrame(w, h, i, n) : renderRackFrame(w, h, i, n));
    std::cerr << "\rrendering " << scene << " " << w << "x" << h << " frame " << (i + 1) << "/" << n << std::flush;
  }
  std::cerr << "\n";
  return out;
}

int profile(const Options& o)
{
  const std::vector<Frame> fs = frames(o.scene, o.profile_w, o.profile_h, o.run.frames, o.real_pcd);
  sb::IntegratorConfig c;
  c.resolution_m = o.resolution;
  c.num_threads = o.threads;
  if (o.projective)
  {
    if (o.scene == "real")
    {
      std::cerr << "bench_builder: --scheme projective needs a rendered scene (the real PCD has no image)\n";
      return 2;
    }
    c.scheme = sb::IntegrationScheme::kProjective;
  }
  std::puts(profileLine(fs, c).c_str());
  return 0;
}
}  // namespace

int main(int argc, char** argv)
{
  const Options o = parse(argc, argv);
  if (o.profile_w > 0 && o.iou_only)
  {
    const std::vector<Frame> fs = frames(o.scene, o.profile_w, o.profile_h, o.run.frames, "");
    std::puts(projectiveIouLine(fs, o.run.frames, o.threads).c_str());
    return 0;
  }
  if (o.profile_w > 0)
    return profile(o);
  std::vector<Row> rows;
  std::vector<Frame> aisle, rack_vga;
  LibTrees rack_lib;
  for (auto wh : { std::make_pair(640, 480), std::make_pair(320, 240) })
  {
    std::vector<Frame> rack = frames("rack", wh.first, wh.second, o.run.frames, "");
    const bool vga = wh.first == 640;
    for (double res : { 0.02, 0.05 })
      rows.push_back(runCase("rack", rack, wh.first, wh.second, res, o.run, vga && res == 0.02 ? &rack_lib : nullptr));
    if (vga)
      rack_vga = std::move(rack);
  }
  aisle = frames("aisle", 640, 480, o.run.frames, "");
  LibTrees aisle_lib;
  rows.push_back(runCase("aisle 3-4 m", aisle, 640, 480, 0.02, o.run, &aisle_lib));
  std::string real_note;
  if (!o.real_pcd.empty())
  {
    rows.push_back(runCase("real: " + o.real_name, realFrames(o.real_pcd, o.run.frames), 640, 480, 0.02, o.run));
    real_note = "Real frame: " + o.real_name + " (mOSD, Kinect 640x480, sensor at the origin, NaNs dropped), the same "
                "cloud integrated again each frame.";
  }
  else
    real_note = "Real frame: not measured (" + (o.real_absent.empty() ? std::string("no --real-pcd") : o.real_absent) + ").";
  const std::vector<ProjectiveCase> projective = {
    { "rack", &rack_vga, rack_lib.discrete.get(), rack_lib.plain.get(), std::nullopt },
    { "aisle 3-4 m", &aisle, aisle_lib.discrete.get(), aisle_lib.plain.get(), std::nullopt }
  };
  const std::string md = timingTable(rows, o.run, real_note) + "\n" + rayCapSection(aisle, aisle_lib, o.run) + "\n" +
                         projectiveSection(projective, o.run);
  std::cout << md;
  if (!o.out.empty())
    std::ofstream(o.out) << md;
  return 0;
}
