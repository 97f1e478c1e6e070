// ROS glue: turns device frames into the openni2_camera topics (relative, remappable), each an
// image_transport camera (image + camera_info):
//   rgb/image_raw (rgb8),  depth_registered/image_raw (16UC1 mm)   (registration on), or
//   depth/image_raw                                                (registration off).
// camera_info comes from camera_info_manager (~camera_info_url, ~depth_camera_info_url), which
// also serves rgb/set_camera_info (depth/set_camera_info) for camera_calibration.
#pragma once

#include <camera_info_manager/camera_info_manager.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <string>

#include "openni2_camera_lite/driver_config.h"
#include "openni2_camera_lite/openni2_device.h"

namespace openni2_camera_lite
{
/// One stream's camera_info source: its camera_info_manager and the device's intrinsics to fall
/// back on.
struct InfoSource
{
  std::unique_ptr<camera_info_manager::CameraInfoManager> manager;
  Intrinsics device;
  std::string name;         ///< for the log
  std::string last_reason;  ///< the choice logged last, so a change (set_camera_info) is logged once
};

class FramePublisher
{
public:
  /// Advertises the topics under nh and loads the calibrations named in config; a URL that is
  /// invalid or does not load is logged and the device's intrinsics are used.
  FramePublisher(ros::NodeHandle& nh, const DriverConfig& config, const Intrinsics& rgb,
                 const Intrinsics& depth, bool registered);

  /// Publish one frame, stamped on the ROS clock via the device clock (so the depth and colour
  /// frames of one pair keep their tiny, true time difference).
  void publish(StreamKind kind, const Frame& frame);

private:
  ros::Time stamp(uint64_t device_time_us);
  sensor_msgs::CameraInfo cameraInfo(InfoSource& source);

  DriverConfig config_;
  bool registered_;
  image_transport::ImageTransport transport_;
  image_transport::CameraPublisher rgb_pub_, depth_pub_;
  InfoSource rgb_info_, depth_info_;
  bool clock_anchored_ = false;
  ros::Time anchor_ros_;
  uint64_t anchor_device_us_ = 0;
};

}  // namespace openni2_camera_lite
