// Configuration of the OpenNI2 camera driver and the pinhole intrinsics it publishes.
// ROS-free: the node copies rosparams into DriverConfig in ros_params.cpp only.
#pragma once

#include <array>
#include <string>

namespace openni2_camera_lite
{
/// What to open and how to stream it.
struct DriverConfig
{
  std::string device_uri;        ///< OpenNI2 URI; empty = the first device found
  int width_px = 640;            ///< 640x480 or 320x240 (both streams)
  int height_px = 480;
  int fps_hz = 30;               ///< 30 (or 60 at QVGA on some devices)
  bool depth_registration = true;  ///< hardware depth-to-colour registration
  bool color_enabled = true;     ///< stream RGB as well as depth
  int wait_timeout_ms = 2000;    ///< frame wait before a "no frames" warning [ms]
  /// Image frames are optical frames (z forward, x right, y down; REP 103), named *_optical_frame.
  std::string rgb_frame_id = "camera_rgb_optical_frame";    ///< RGB and registered depth
  std::string depth_frame_id = "camera_depth_optical_frame";  ///< unregistered depth
  /// camera_info_manager URLs (file:///..., package://...). Empty: camera_info_manager's default
  /// file, ${ROS_HOME}/camera_info/NAME.yaml, if it exists, else the device's intrinsics.
  std::string camera_info_url;        ///< RGB, and registered depth (it has the RGB geometry)
  std::string depth_camera_info_url;  ///< unregistered depth

  /// Empty when valid, otherwise a message naming the bad field.
  std::string validate() const;
};

/// True when frame_id ends in "_optical_frame" and has a prefix before it.
bool isOpticalFrameName(const std::string& frame_id);

/// Pinhole intrinsics of an undistorted image [px].
struct Intrinsics
{
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width_px = 0, height_px = 0;

  /// Row-major 3x3 K and 3x4 P as sensor_msgs/CameraInfo wants them.
  std::array<double, 9> k() const;
  std::array<double, 12> p() const;
};

/// Intrinsics of a width x height image with the given fields of view [rad]; the principal
/// point is the image centre (pixel centres at integer coordinates), as OpenNI2 reports.
/// Throws std::invalid_argument for non-positive sizes or angles outside (0, pi).
Intrinsics intrinsicsFromFov(int width_px, int height_px, double hfov_rad, double vfov_rad);

}  // namespace openni2_camera_lite
