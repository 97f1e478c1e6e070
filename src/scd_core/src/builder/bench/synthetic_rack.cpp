#include "synthetic_rack.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace bench
{
namespace
{
struct Box
{
  octomap::point3d lo, hi;
};

/** One rack section: 3 posts, 4 shelves with rows of small boxes, spanning x0..x0+2.4, y0..y0+depth. */
void addRack(std::vector<Box>* boxes, float x0, float y0, float depth)
{
  for (float x : { x0, x0 + 1.2f, x0 + 2.4f })
    boxes->push_back({ { x - 0.03f, y0, 0.f }, { x + 0.03f, y0 + depth, 2.0f } });
  for (float z : { 0.3f, 0.8f, 1.3f, 1.8f })
  {
    boxes->push_back({ { x0, y0, z - 0.02f }, { x0 + 2.4f, y0 + depth, z } });
    for (float x = x0 + 0.1f; x < x0 + 2.25f; x += 0.36f)
      boxes->push_back({ { x, y0 + 0.1f, z }, { x + 0.3f, y0 + depth - 0.1f, z + 0.25f } });  // STAMINA-like box
  }
}

/** Rack 2.4 m wide at y = 1.6..2.2 m; floor; back wall at 3 m. */
std::vector<Box> rackScene()
{
  std::vector<Box> boxes;
  boxes.push_back({ { -4.f, -1.f, -0.05f }, { 4.f, 4.f, 0.f } });  // floor
  boxes.push_back({ { -4.f, 3.0f, 0.f }, { 4.f, 3.1f, 3.f } });    // back wall
  addRack(&boxes, -1.2f, 1.6f, 0.6f);
  return boxes;
}

constexpr float kAisleRackY = 3.0f, kAisleRackDepth = 0.6f, kAisleWallY = 4.0f;
constexpr float kAisleRackX0 = -4.8f, kAisleRackX1 = 4.8f;  // four sections

/** A rack row along x with its face 3 m from the camera path (y = 0), a wall behind, floor. */
std::vector<Box> aisleScene()
{
  std::vector<Box> boxes;
  boxes.push_back({ { -8.f, -1.f, -0.05f }, { 8.f, 5.f, 0.f } });                   // floor
  boxes.push_back({ { -8.f, kAisleWallY, 0.f }, { 8.f, kAisleWallY + 0.1f, 3.f } });  // wall
  for (float x0 = kAisleRackX0; x0 < kAisleRackX1 - 1.f; x0 += 2.4f)
    addRack(&boxes, x0, kAisleRackY, kAisleRackDepth);
  return boxes;
}

/** Distance along the ray to the nearest box, or infinity. */
float castRay(const std::vector<Box>& boxes, const octomap::point3d& o, const octomap::point3d& d)
{
  float best = std::numeric_limits<float>::infinity();
  for (const Box& b : boxes)
  {
    float t0 = 0.f, t1 = best;
    for (unsigned a = 0; a < 3 && t0 <= t1; ++a)
    {
      const float inv = 1.f / d(a);
      float ta = (b.lo(a) - o(a)) * inv, tb = (b.hi(a) - o(a)) * inv;
      if (ta > tb)
        std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 <= t1 && t0 > 0.f)
      best = t0;
  }
  return best;
}

/** A pinhole camera at origin looking at target (58 x 45 deg FoV); returns in [0.5, max_depth_m]. */
Frame render(const std::vector<Box>& boxes, const octomap::point3d& origin, const octomap::point3d& target,
             int width, int height, float max_depth_m, unsigned seed)
{
  Frame f;
  f.origin = origin;
  // Camera axes in the world: forward looks at the target, right is horizontal, down completes.
  const octomap::point3d fwd = (target - f.origin).normalized();
  const octomap::point3d right = fwd.cross(octomap::point3d(0, 0, 1)).normalized();
  const octomap::point3d down = fwd.cross(right);
  const double fx = (width / 2.0) / std::tan(29.0 * M_PI / 180.0), fy = (height / 2.0) / std::tan(22.5 * M_PI / 180.0);
  std::mt19937 rng(seed);
  std::normal_distribution<float> unit(0.f, 1.f);
  f.points.reserve(std::size_t(width) * height);
  f.depth_m.assign(std::size_t(width) * height, std::numeric_limits<float>::quiet_NaN());
  f.image.intrinsics = { width, height, fx, fy, width / 2.0 - 0.5, height / 2.0 - 0.5 };
  f.image.step_bytes = std::size_t(width) * sizeof(float);
  f.image.origin = origin;
  for (unsigned i = 0; i < 3; ++i)
  {
    f.image.rotation[i][0] = right(i);  // optical x
    f.image.rotation[i][1] = down(i);   // optical y
    f.image.rotation[i][2] = fwd(i);    // optical z
  }
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const float px = float((u + 0.5 - width / 2.0) / fx), py = float((v + 0.5 - height / 2.0) / fy);
      const octomap::point3d ray = fwd + right * px + down * py;  // z = 1 in the optical frame
      float z = castRay(boxes, f.origin, ray);                     // depth, since |ray.fwd| = 1
      if (!(z >= 0.5f && z <= max_depth_m))
        continue;  // out of the sensor's range: no return
      z += (0.0012f + 0.0019f * (z - 0.4f) * (z - 0.4f)) * unit(rng);
      f.points.push_back(f.origin + ray * z);
      f.depth_m[std::size_t(v) * width + u] = z;
    }
  return f;
}
}  // namespace

Frame renderRackFrame(int width, int height, int i, int n)
{
  static const std::vector<Box> boxes = rackScene();
  const float s = n > 1 ? float(i) / float(n - 1) : 0.5f;
  const octomap::point3d origin(-0.8f + 1.6f * s, 0.1f, 1.1f), target(0.6f * (s - 0.5f), 1.9f, 0.9f);
  return render(boxes, origin, target, width, height, 3.5f, 1234 + i);
}

Frame renderAisleFrame(int width, int height, int i, int n)
{
  static const std::vector<Box> boxes = aisleScene();
  const float s = n > 1 ? float(i) / float(n - 1) : 0.5f;
  // 2 m of travel along the aisle, looking straight across and slightly down at the rack.
  const octomap::point3d origin(-1.f + 2.f * s, 0.f, 1.1f), target(origin.x(), kAisleRackY, 0.9f);
  return render(boxes, origin, target, width, height, 5.0f, 4321 + i);
}

void aisleRackBox(octomap::point3d* lo, octomap::point3d* hi)
{
  *lo = octomap::point3d(kAisleRackX0 - 0.03f, kAisleRackY, 0.f);
  *hi = octomap::point3d(kAisleRackX1 + 0.03f, kAisleRackY + kAisleRackDepth, 2.1f);
}
}  // namespace bench
