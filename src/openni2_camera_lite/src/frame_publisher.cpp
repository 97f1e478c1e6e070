#include "openni2_camera_lite/frame_publisher.h"

#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>

#include "openni2_camera_lite/camera_info.h"

namespace openni2_camera_lite
{
namespace
{
/// A camera_info_manager under nh/ns (its set_camera_info service lives there) with url loaded.
InfoSource makeInfoSource(ros::NodeHandle& nh, const std::string& ns, const std::string& camera_name,
                          const std::string& url_param, const std::string& url, const Intrinsics& device)
{
  InfoSource source;
  source.name = ns;
  source.device = device;
  source.manager =
      std::make_unique<camera_info_manager::CameraInfoManager>(ros::NodeHandle(nh, ns), camera_name);
  // Loaded here, not lazily on the first frame, so a bad URL is reported at start. A URL that
  // fails leaves the manager empty (it does not fall back to its default file), so the stream
  // publishes the device's intrinsics.
  const bool valid = source.manager->validateURL(url);
  if (!source.manager->loadCameraInfo(url) && !url.empty())
    ROS_WARN_STREAM("openni2_camera_lite: ~" << url_param << " '" << url << "' "
                                              << (valid ? "could not be loaded" : "is not a file:// or package:// URL")
                                              << "; using the device's intrinsics");
  return source;
}
}  // namespace

FramePublisher::FramePublisher(ros::NodeHandle& nh, const DriverConfig& config, const Intrinsics& rgb,
                               const Intrinsics& depth, bool registered)
  : config_(config), registered_(registered), transport_(nh)
{
  depth_pub_ = transport_.advertiseCamera(registered ? "depth_registered/image_raw" : "depth/image_raw", 5);
  if (config.color_enabled)
    rgb_pub_ = transport_.advertiseCamera("rgb/image_raw", 5);
  // Registered depth has the RGB geometry, so it shares the RGB calibration.
  rgb_info_ = makeInfoSource(nh, "rgb", "openni2_rgb", "camera_info_url", config.camera_info_url, rgb);
  if (!registered)
    depth_info_ = makeInfoSource(nh, "depth", "openni2_depth", "depth_camera_info_url",
                                 config.depth_camera_info_url, depth);
  cameraInfo(rgb_info_);  // logs the choice at start
  if (!registered)
    cameraInfo(depth_info_);
}

sensor_msgs::CameraInfo FramePublisher::cameraInfo(InfoSource& source)
{
  // Asked every frame: camera_calibration may set a new calibration while we stream.
  CameraInfoChoice choice = chooseCameraInfo(source.manager->getCameraInfo(), source.device);
  if (choice.reason != source.last_reason)
  {
    if (choice.calibrated || source.last_reason.empty())
      ROS_INFO_STREAM("openni2_camera_lite: " << source.name << " camera_info: " << choice.reason);
    else
      ROS_WARN_STREAM("openni2_camera_lite: " << source.name << " camera_info: " << choice.reason);
    source.last_reason = choice.reason;
  }
  return choice.info;
}

ros::Time FramePublisher::stamp(uint64_t device_time_us)
{
  const ros::Time now = ros::Time::now();
  const double device_s = (static_cast<double>(device_time_us) - anchor_device_us_) * 1e-6;
  // Re-anchor on the first frame and whenever the device clock jumps (reset, wrap) by > 1 s.
  if (!clock_anchored_ || std::fabs((anchor_ros_ + ros::Duration(device_s) - now).toSec()) > 1.0)
  {
    anchor_ros_ = now;
    anchor_device_us_ = device_time_us;
    clock_anchored_ = true;
    return now;
  }
  return anchor_ros_ + ros::Duration(device_s);
}

void FramePublisher::publish(StreamKind kind, const Frame& frame)
{
  const ros::Time t = stamp(frame.device_time_us);
  const bool depth = kind == StreamKind::Depth;
  // Registered depth lives in the RGB optical frame, with the RGB intrinsics.
  const bool rgb_geometry = !depth || registered_;
  sensor_msgs::Image img;
  img.header.stamp = t;
  img.header.frame_id = rgb_geometry ? config_.rgb_frame_id : config_.depth_frame_id;
  img.width = frame.width_px;
  img.height = frame.height_px;
  img.encoding = depth ? sensor_msgs::image_encodings::TYPE_16UC1 : sensor_msgs::image_encodings::RGB8;
  img.is_bigendian = 0;
  img.step = frame.width_px * frame.bytes_per_pixel;
  img.data = frame.data;
  sensor_msgs::CameraInfo info = cameraInfo(rgb_geometry ? rgb_info_ : depth_info_);
  info.header = img.header;
  (depth ? depth_pub_ : rgb_pub_).publish(img, info);
}

}  // namespace openni2_camera_lite
