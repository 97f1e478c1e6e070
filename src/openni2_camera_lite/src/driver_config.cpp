#include "openni2_camera_lite/driver_config.h"

#include <cmath>
#include <stdexcept>

namespace openni2_camera_lite
{
std::string DriverConfig::validate() const
{
  const bool vga = width_px == 640 && height_px == 480;
  const bool qvga = width_px == 320 && height_px == 240;
  if (!vga && !qvga)
    return "width_px x height_px must be 640x480 or 320x240, got " + std::to_string(width_px) +
           "x" + std::to_string(height_px);
  if (fps_hz != 30 && fps_hz != 60)
    return "fps_hz must be 30 or 60, got " + std::to_string(fps_hz);
  if (wait_timeout_ms <= 0)
    return "wait_timeout_ms must be > 0";
  for (const std::string* id : { &rgb_frame_id, &depth_frame_id })
    if (!isOpticalFrameName(*id))
      return "rgb_frame_id and depth_frame_id must name optical frames (REP 103: z forward), "
             "ending in _optical_frame; got '" + *id + "'";
  return "";
}

bool isOpticalFrameName(const std::string& frame_id)
{
  static const std::string suffix = "_optical_frame";
  return frame_id.size() > suffix.size() &&
         frame_id.compare(frame_id.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::array<double, 9> Intrinsics::k() const
{
  return { fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0 };
}

std::array<double, 12> Intrinsics::p() const
{
  return { fx, 0.0, cx, 0.0, 0.0, fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0 };
}

Intrinsics intrinsicsFromFov(int width_px, int height_px, double hfov_rad, double vfov_rad)
{
  if (width_px <= 0 || height_px <= 0)
    throw std::invalid_argument("intrinsicsFromFov: image size must be positive");
  if (!(hfov_rad > 0 && hfov_rad < M_PI) || !(vfov_rad > 0 && vfov_rad < M_PI))
    throw std::invalid_argument("intrinsicsFromFov: fields of view must be in (0, pi) rad");
  Intrinsics in;
  in.width_px = width_px;
  in.height_px = height_px;
  in.fx = width_px / 2.0 / std::tan(hfov_rad / 2.0);
  in.fy = height_px / 2.0 / std::tan(vfov_rad / 2.0);
  in.cx = (width_px - 1) / 2.0;
  in.cy = (height_px - 1) / 2.0;
  return in;
}

}  // namespace openni2_camera_lite
