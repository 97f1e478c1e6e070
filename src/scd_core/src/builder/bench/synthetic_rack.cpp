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

/** Rack 2.4 m wide at y = 1.6..2.2 m: 3 posts, 4 shelves, rows of small boxes; floor; back wall. */
std::vector<Box> rackScene()
{
  std::vector<Box> boxes;
  boxes.push_back({ { -4.f, -1.f, -0.05f }, { 4.f, 4.f, 0.f } });  // floor
  boxes.push_back({ { -4.f, 3.0f, 0.f }, { 4.f, 3.1f, 3.f } });    // back wall
  for (float x : { -1.2f, 0.f, 1.2f })
    boxes.push_back({ { x - 0.03f, 1.6f, 0.f }, { x + 0.03f, 2.2f, 2.0f } });
  for (float z : { 0.3f, 0.8f, 1.3f, 1.8f })
  {
    boxes.push_back({ { -1.2f, 1.6f, z - 0.02f }, { 1.2f, 2.2f, z } });
    for (float x = -1.1f; x < 1.05f; x += 0.36f)
      boxes.push_back({ { x, 1.7f, z }, { x + 0.3f, 2.1f, z + 0.25f } });  // STAMINA-like box
  }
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
}  // namespace

Frame renderRackFrame(int width, int height, int i, int n)
{
  static const std::vector<Box> boxes = rackScene();
  const float s = n > 1 ? float(i) / float(n - 1) : 0.5f;
  Frame f;
  f.origin = octomap::point3d(-0.8f + 1.6f * s, 0.1f, 1.1f);
  // Camera axes in the world: forward looks at the rack centre, right is horizontal, down completes.
  const octomap::point3d target(0.6f * (s - 0.5f), 1.9f, 0.9f);
  const octomap::point3d fwd = (target - f.origin).normalized();
  const octomap::point3d right = fwd.cross(octomap::point3d(0, 0, 1)).normalized();
  const octomap::point3d down = fwd.cross(right);
  const double fx = (width / 2.0) / std::tan(29.0 * M_PI / 180.0), fy = (height / 2.0) / std::tan(22.5 * M_PI / 180.0);
  std::mt19937 rng(1234 + i);
  std::normal_distribution<float> unit(0.f, 1.f);
  f.points.reserve(std::size_t(width) * height);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
    {
      const float px = float((u + 0.5 - width / 2.0) / fx), py = float((v + 0.5 - height / 2.0) / fy);
      const octomap::point3d ray = fwd + right * px + down * py;  // z = 1 in the optical frame
      float z = castRay(boxes, f.origin, ray);                     // depth, since |ray.fwd| = 1
      if (!(z >= 0.5f && z <= 3.5f))
        continue;  // out of the sensor's range: no return
      z += (0.0012f + 0.0019f * (z - 0.4f) * (z - 0.4f)) * unit(rng);
      f.points.push_back(f.origin + ray * z);
    }
  return f;
}
}  // namespace bench
