#include "openni2_camera_lite/ros_params.h"

#include <sstream>

namespace openni2_camera_lite
{
DriverConfig readDriverConfig(const ros::NodeHandle& pnh)
{
  DriverConfig c;
  pnh.param("device_uri", c.device_uri, c.device_uri);
  pnh.param("width_px", c.width_px, c.width_px);
  pnh.param("height_px", c.height_px, c.height_px);
  pnh.param("fps_hz", c.fps_hz, c.fps_hz);
  pnh.param("depth_registration", c.depth_registration, c.depth_registration);
  pnh.param("color_enabled", c.color_enabled, c.color_enabled);
  pnh.param("wait_timeout_ms", c.wait_timeout_ms, c.wait_timeout_ms);
  pnh.param("rgb_frame_id", c.rgb_frame_id, c.rgb_frame_id);
  pnh.param("depth_frame_id", c.depth_frame_id, c.depth_frame_id);
  pnh.param("camera_info_url", c.camera_info_url, c.camera_info_url);
  pnh.param("depth_camera_info_url", c.depth_camera_info_url, c.depth_camera_info_url);
  return c;
}

std::string describe(const DriverConfig& c)
{
  std::ostringstream s;
  s << "device_uri='" << c.device_uri << "' " << c.width_px << "x" << c.height_px << "@"
    << c.fps_hz << "Hz depth_registration=" << c.depth_registration
    << " color_enabled=" << c.color_enabled << " wait_timeout_ms=" << c.wait_timeout_ms
    << " rgb_frame_id=" << c.rgb_frame_id << " depth_frame_id=" << c.depth_frame_id
    << " camera_info_url='" << c.camera_info_url << "' depth_camera_info_url='" << c.depth_camera_info_url << "'";
  return s.str();
}
}  // namespace openni2_camera_lite
