#include "scd_core/builder/depth_to_points.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace spatial_change_detection
{
namespace builder
{
namespace
{
void checkInputs(std::size_t step_bytes, std::size_t pixel_bytes, const PinholeIntrinsics& k, int stride)
{
  k.validate();
  if (step_bytes < std::size_t(k.width) * pixel_bytes)
    throw std::invalid_argument("depth image row step is smaller than width * pixel size");
  if (stride < 1)
    throw std::invalid_argument("depth image stride must be >= 1");
}

/** Calls depth_m(pixel) for each sampled pixel; finite positive depths become points. */
template <class Pixel, class ToMetres>
void convert(const Pixel* data, std::size_t step_bytes, const PinholeIntrinsics& k, int stride, ToMetres to_m,
             octomap::Pointcloud* out)
{
  out->clear();
  out->reserve(std::size_t(k.width / stride + 1) * std::size_t(k.height / stride + 1));
  // Per-column ray slopes, computed once per image instead of once per pixel.
  std::vector<float> slope_x;
  for (int u = 0; u < k.width; u += stride)
    slope_x.push_back(float((u - k.cx) / k.fx));
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  for (int v = 0; v < k.height; v += stride)
  {
    const auto* row = reinterpret_cast<const Pixel*>(bytes + std::size_t(v) * step_bytes);
    const float slope_y = float((v - k.cy) / k.fy);
    for (int u = 0, c = 0; u < k.width; u += stride, ++c)
    {
      const float z = to_m(row[u]);
      if (std::isfinite(z) && z > 0.f)
        out->push_back(slope_x[c] * z, slope_y * z, z);
    }
  }
}
}  // namespace

void PinholeIntrinsics::validate() const
{
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("camera intrinsics: width and height must be > 0");
  if (!(std::isfinite(fx) && std::isfinite(fy) && std::isfinite(cx) && std::isfinite(cy) && fx > 0. && fy > 0.))
    throw std::invalid_argument("camera intrinsics: fx, fy must be finite and > 0, cx, cy finite (is K all zero?)");
}

void depthMmToPoints(const std::uint16_t* data, std::size_t step_bytes, const PinholeIntrinsics& k, int stride,
                     octomap::Pointcloud* out)
{
  checkInputs(step_bytes, sizeof(std::uint16_t), k, stride);
  convert(data, step_bytes, k, stride, [](std::uint16_t mm) { return 0.001f * float(mm); }, out);
}

void depthMToPoints(const float* data, std::size_t step_bytes, const PinholeIntrinsics& k, int stride,
                    octomap::Pointcloud* out)
{
  checkInputs(step_bytes, sizeof(float), k, stride);
  convert(data, step_bytes, k, stride, [](float m) { return m; }, out);
}

}  // namespace builder
}  // namespace spatial_change_detection
