#include "scd_core/builder/organised_cloud.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace spatial_change_detection
{
namespace builder
{
namespace
{
constexpr double kMaxResidualPx = 0.05;
constexpr std::size_t kMinPoints = 16;

bool fail(std::string* why, const std::string& text)
{
  if (why)
    *why = text;
  return false;
}

/** Least squares pixel = f * slope + c over (slope, pixel) pairs; @return false if degenerate. */
struct LineFit
{
  double n = 0, sa = 0, sp = 0, saa = 0, sap = 0;
  void add(double a, double p)
  {
    n += 1;
    sa += a;
    sp += p;
    saa += a * a;
    sap += a * p;
  }
  bool solve(double* f, double* c) const
  {
    const double det = n * saa - sa * sa;
    if (!(det > 0.))
      return false;
    *f = (n * sap - sa * sp) / det;
    *c = (sp - *f * sa) / n;
    return std::isfinite(*f) && std::isfinite(*c) && *f > 0.;
  }
};

std::uint32_t offsetOf(const PackedCloud& cloud, const char* name)
{
  for (const PackedField& f : cloud.fields)
    if (f.name == name)
    {
      if (f.datatype != PackedField::kFloat32 || std::size_t(f.offset) + 4 > cloud.point_step)
        throw std::invalid_argument(std::string("PointCloud2 field '") + name + "' is not FLOAT32 within point_step");
      return f.offset;
    }
  throw std::invalid_argument(std::string("PointCloud2 has no field '") + name + "'");
}
}  // namespace

bool organisedDepthFrame(const PackedCloud& cloud, const octomath::Pose6D& sensor_to_map, std::vector<float>* depth,
                         DepthFrame* frame, std::string* why)
{
  const std::uint32_t ox = offsetOf(cloud, "x"), oy = offsetOf(cloud, "y"), oz = offsetOf(cloud, "z");
  if (cloud.is_bigendian)
    throw std::invalid_argument("PointCloud2 is big-endian");
  if (std::size_t(cloud.row_step) < std::size_t(cloud.width) * cloud.point_step ||
      cloud.data_size < std::size_t(cloud.row_step) * cloud.height)
    throw std::invalid_argument("PointCloud2 data is shorter than width x height x point_step");
  if (cloud.height < 2 || cloud.width < 2)
    return fail(why, "the cloud is not organised (height " + std::to_string(cloud.height) + ")");
  const int w = int(cloud.width), h = int(cloud.height);
  depth->assign(std::size_t(w) * h, std::numeric_limits<float>::quiet_NaN());
  LineFit fu, fv;
  std::vector<float> slope_u, slope_v;  // x / z and y / z per pixel, NaN without a return
  slope_u.assign(depth->size(), std::numeric_limits<float>::quiet_NaN());
  slope_v.assign(depth->size(), std::numeric_limits<float>::quiet_NaN());
  std::size_t valid = 0;
  for (int v = 0; v < h; ++v)
  {
    const std::uint8_t* row = cloud.data + std::size_t(v) * cloud.row_step;
    for (int u = 0; u < w; ++u)
    {
      const std::uint8_t* p = row + std::size_t(u) * cloud.point_step;
      float x, y, z;
      std::memcpy(&x, p + ox, 4);
      std::memcpy(&y, p + oy, 4);
      std::memcpy(&z, p + oz, 4);
      if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && z > 0.f))
        continue;
      const std::size_t i = std::size_t(v) * w + u;
      (*depth)[i] = z;
      slope_u[i] = x / z;
      slope_v[i] = y / z;
      fu.add(slope_u[i], u);
      fv.add(slope_v[i], v);
      ++valid;
    }
  }
  if (valid < kMinPoints)
    return fail(why, "only " + std::to_string(valid) + " points with a return");
  PinholeIntrinsics& k = frame->intrinsics;
  k.width = w;
  k.height = h;
  if (!fu.solve(&k.fx, &k.cx) || !fv.solve(&k.fy, &k.cy))
    return fail(why, "the points span under 2 rows or columns, or x / z does not grow with the column");
  double worst = 0.;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
    {
      const std::size_t i = std::size_t(v) * w + u;
      if (std::isnan(slope_u[i]))
        continue;
      const double du = std::fabs(k.fx * slope_u[i] + k.cx - u), dv = std::fabs(k.fy * slope_v[i] + k.cy - v);
      worst = std::max(worst, std::max(du, dv));
    }
  if (!(worst <= kMaxResidualPx))
    return fail(why, "the points are no pinhole image in their frame (residual " + std::to_string(worst) +
                         " px; is the cloud in the camera's optical frame?)");
  frame->depth_m = depth->data();
  frame->step_bytes = std::size_t(w) * sizeof(float);
  frame->origin = sensor_to_map.trans();
  std::vector<double> r;
  sensor_to_map.rot().toRotMatrix(r);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      frame->rotation[i][j] = r[3 * i + j];
  return true;
}

}  // namespace builder
}  // namespace spatial_change_detection
