// Projective integration of depth frames (IntegrationScheme::kProjective) against the ray-cast
// tree (= insertPointCloud(discretize = true)): IoU of occupied and free voxels, crop, range, bad input.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <memory>

#include "scd_core/builder/fast_integrator.h"

namespace sb = spatial_change_detection::builder;

namespace
{
/** A depth image of a wall x = 2.5 m with a box in front of it, seen from a tilted camera. */
struct TestFrame
{
  std::vector<float> depth;
  sb::DepthFrame frame;
  octomap::Pointcloud points;  // the same returns in the world frame
};

double slab(const double o[3], const double d[3], const double lo[3], const double hi[3])
{
  double t0 = 0., t1 = std::numeric_limits<double>::infinity();
  for (unsigned a = 0; a < 3; ++a)
  {
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1 && t0 > 0. ? t0 : std::numeric_limits<double>::infinity();
}

TestFrame render(int w = 320, int h = 240, double max_depth_m = 3.2)
{
  TestFrame t;
  sb::DepthFrame& f = t.frame;
  f.intrinsics = { w, h, 0.9 * w, 0.9 * w, 0.5 * w - 0.3, 0.5 * h + 0.7 };
  f.step_bytes = std::size_t(w) * sizeof(float);
  f.origin = octomap::point3d(0.13f, 0.21f, 1.07f);
  // Looking along +x, yawed 12 deg and pitched 8 deg down: optical z forward, x right, y down.
  const double yaw = 0.21, pitch = 0.14;
  const double fwd[3] = { std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), -std::sin(pitch) };
  const double right[3] = { std::sin(yaw), -std::cos(yaw), 0. };
  const double down[3] = { fwd[1] * right[2] - fwd[2] * right[1], fwd[2] * right[0] - fwd[0] * right[2],
                           fwd[0] * right[1] - fwd[1] * right[0] };
  for (unsigned i = 0; i < 3; ++i)
  {
    f.rotation[i][0] = right[i];
    f.rotation[i][1] = down[i];
    f.rotation[i][2] = fwd[i];
  }
  const double wall_lo[3] = { 2.5, -5., -5. }, wall_hi[3] = { 2.6, 5., 5. };
  const double box_lo[3] = { 1.2, -0.1, 0.7 }, box_hi[3] = { 1.6, 0.4, 1.3 };
  const double o[3] = { f.origin.x(), f.origin.y(), f.origin.z() };
  t.depth.assign(std::size_t(w) * h, std::numeric_limits<float>::quiet_NaN());
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
    {
      const double sx = (u - f.intrinsics.cx) / f.intrinsics.fx, sy = (v - f.intrinsics.cy) / f.intrinsics.fy;
      double d[3];
      for (unsigned i = 0; i < 3; ++i)
        d[i] = fwd[i] + sx * right[i] + sy * down[i];  // z-depth 1 along this pixel
      const double z = std::min(slab(o, d, wall_lo, wall_hi), slab(o, d, box_lo, box_hi));
      if (z > max_depth_m)
        continue;  // no return
      t.depth[std::size_t(v) * w + u] = float(z);
    }
  f.depth_m = t.depth.data();
  return t;
}

void leafKeys(const octomap::OcTree& tree, std::vector<std::uint64_t>* occ, std::vector<std::uint64_t>* fre)
{
  octomap::OcTree expanded(tree);
  expanded.expand();
  for (auto it = expanded.begin_leafs(); it != expanded.end_leafs(); ++it)
  {
    const octomap::OcTreeKey k = it.getKey();
    (expanded.isNodeOccupied(*it) ? occ : fre)->push_back(std::uint64_t(k[0]) | (std::uint64_t(k[1]) << 16) |
                                                         (std::uint64_t(k[2]) << 32));
  }
  std::sort(occ->begin(), occ->end());
  std::sort(fre->begin(), fre->end());
}

double iou(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b)
{
  std::vector<std::uint64_t> both;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  const std::size_t either = a.size() + b.size() - both.size();
  return either == 0 ? 1. : double(both.size()) / double(either);
}

struct Iou
{
  double occupied, free;
};

Iou compare(const octomap::OcTree& a, const octomap::OcTree& b)
{
  std::vector<std::uint64_t> oa, fa, ob, fb;
  leafKeys(a, &oa, &fa);
  leafKeys(b, &ob, &fb);
  EXPECT_GT(oa.size(), 1000u);
  EXPECT_GT(fa.size(), 10000u);
  return { iou(oa, ob), iou(fa, fb) };
}

sb::IntegratorConfig config(sb::IntegrationScheme scheme, int threads = 2)
{
  sb::IntegratorConfig c;
  c.resolution_m = 0.02;
  c.num_threads = threads;
  c.scheme = scheme;
  return c;
}

std::unique_ptr<octomap::OcTree> build(const sb::IntegratorConfig& c, const sb::DepthFrame& f, int repeats = 1)
{
  sb::FastIntegrator integrator(c);
  auto tree = integrator.makeTree();
  for (int i = 0; i < repeats; ++i)
    integrator.integrate(f, *tree);
  return tree;
}

/** True if the serialised trees are equal. */
bool sameTree(const octomap::OcTree& a, const octomap::OcTree& b)
{
  std::stringstream fa, fb;
  a.writeData(fa);
  b.writeData(fb);
  return fa.str() == fb.str();
}
}  // namespace

TEST(ProjectiveIntegration, RayCastSchemeOnAFrameIsLiboctomapsDiscretizedInsert)
{
  const TestFrame t = render();
  const auto ours = build(config(sb::IntegrationScheme::kRayCast), t.frame);
  octomap::OcTree lib(0.02);
  sb::FastIntegrator(config(sb::IntegrationScheme::kRayCast)).applySensorModel(lib);
  octomap::Pointcloud points;
  sb::depthMToPoints(t.frame.depth_m, t.frame.step_bytes, t.frame.intrinsics, 1, &points);
  octomap::Pointcloud world;
  for (const octomap::point3d& p : points)
  {
    const auto& r = t.frame.rotation;
    world.push_back(float(r[0][0] * p.x() + r[0][1] * p.y() + r[0][2] * p.z() + t.frame.origin.x()),
                    float(r[1][0] * p.x() + r[1][1] * p.y() + r[1][2] * p.z() + t.frame.origin.y()),
                    float(r[2][0] * p.x() + r[2][1] * p.y() + r[2][2] * p.z() + t.frame.origin.z()));
  }
  lib.insertPointCloud(world, t.frame.origin, -1., false, true);
  EXPECT_TRUE(sameTree(*ours, lib));
}

TEST(ProjectiveIntegration, AgreesWithRayCastingOnOccupiedAndFreeVoxels)
{
  const TestFrame t = render();
  const auto ray = build(config(sb::IntegrationScheme::kRayCast), t.frame, 2);
  for (int threads : { 1, 2 })
  {
    const auto proj = build(config(sb::IntegrationScheme::kProjective, threads), t.frame, 2);
    const Iou r = compare(*proj, *ray);
    EXPECT_GE(r.occupied, 0.98) << threads << " thread(s)";
    EXPECT_GE(r.free, 0.98) << threads << " thread(s)";
  }
}

TEST(ProjectiveIntegration, ThreadsGiveTheSameTree)
{
  const TestFrame t = render();
  EXPECT_TRUE(sameTree(*build(config(sb::IntegrationScheme::kProjective, 1), t.frame),
                       *build(config(sb::IntegrationScheme::kProjective, 3), t.frame)));
}

TEST(ProjectiveIntegration, AWrongPoseFailsTheBound)
{
  // The bound above must be able to fail: the same image with the camera's pose off by a few
  // degrees (an extrinsics error) marks another space free.
  const TestFrame t = render();
  const auto ray = build(config(sb::IntegrationScheme::kRayCast), t.frame);
  TestFrame wrong = render();
  const double a = 0.05, c = std::cos(a), s = std::sin(a);
  for (unsigned i = 0; i < 3; ++i)
  {
    const double x = wrong.frame.rotation[i][0], z = wrong.frame.rotation[i][2];
    wrong.frame.rotation[i][0] = c * x + s * z;
    wrong.frame.rotation[i][2] = -s * x + c * z;
  }
  const auto proj = build(config(sb::IntegrationScheme::kProjective), wrong.frame);
  const Iou r = compare(*proj, *ray);
  EXPECT_LT(std::min(r.occupied, r.free), 0.9);
}

TEST(ProjectiveIntegration, CropAndMaxRangeBoundTheFreeVoxels)
{
  const TestFrame t = render();
  sb::IntegratorConfig c = config(sb::IntegrationScheme::kProjective);
  c.crop = sb::AxisBox{ octomap::point3d(0.8f, -0.5f, 0.5f), octomap::point3d(2.0f, 0.5f, 1.5f) };
  c.sensor_model.max_range_m = 1.8;
  auto tree = build(c, t.frame);
  const octomap::OcTreeKey lo = tree->coordToKey(c.crop->min), hi = tree->coordToKey(c.crop->max);
  tree->expand();
  std::size_t free = 0;
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it)
  {
    const octomap::OcTreeKey k = it.getKey();
    bool inside = true;
    for (unsigned a = 0; a < 3; ++a)
      inside = inside && k[a] >= lo[a] && k[a] <= hi[a];
    EXPECT_TRUE(inside) << "voxel at " << it.getCoordinate() << " outside the crop box";
    if (!tree->isNodeOccupied(*it))
    {
      ++free;
      EXPECT_LE((it.getCoordinate() - t.frame.origin).norm(), 1.8 + 1e-4) << "free voxel beyond max_range";
    }
  }
  EXPECT_GT(free, 1000u);
}

TEST(ProjectiveIntegration, BadFramesAreRefusedAndLeaveTheTreeAlone)
{
  TestFrame t = render();
  sb::FastIntegrator integrator(config(sb::IntegrationScheme::kProjective));
  auto tree = integrator.makeTree();
  sb::DepthFrame no_data = t.frame;
  no_data.depth_m = nullptr;
  EXPECT_THROW(integrator.integrate(no_data, *tree), std::invalid_argument);
  sb::DepthFrame bad_k = t.frame;
  bad_k.intrinsics.fx = 0.;
  EXPECT_THROW(integrator.integrate(bad_k, *tree), std::invalid_argument);
  sb::DepthFrame short_step = t.frame;
  short_step.step_bytes = 4;
  EXPECT_THROW(integrator.integrate(short_step, *tree), std::invalid_argument);
  sb::DepthFrame nan_pose = t.frame;
  nan_pose.rotation[1][2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(integrator.integrate(nan_pose, *tree), std::invalid_argument);
  EXPECT_EQ(tree->size(), 0u);
}

TEST(ProjectiveIntegration, PixelsWithoutAReturnCarveNothing)
{
  TestFrame t = render();
  std::fill(t.depth.begin(), t.depth.end(), std::numeric_limits<float>::quiet_NaN());
  const auto tree = build(config(sb::IntegrationScheme::kProjective), t.frame);
  // Not even the sensor's own voxel: ray casting starts a ray there only for a return.
  EXPECT_EQ(tree->size(), 0u);
}
