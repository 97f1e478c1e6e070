// OpenNI2 camera driver node: publishes RGB, (registered) depth and camera_info of an ASUS Xtion
// / Kinect. Exits with status 1 and a clear message when no device is present or it cannot be
// set up. The device check comes before any NodeHandle, so it needs no master.
#include <ros/ros.h>

#include "openni2_camera_lite/frame_publisher.h"
#include "openni2_camera_lite/openni2_device.h"
#include "openni2_camera_lite/ros_params.h"

using namespace openni2_camera_lite;

namespace
{
/// Publish frames until shutdown; a missing frame is a throttled warning, not an exit.
void streamUntilShutdown(Openni2Device& device, FramePublisher& publisher,
                         const DriverConfig& config)
{
  StreamKind kind;
  Frame frame;
  while (ros::ok())
  {
    if (device.waitFrame(config.wait_timeout_ms, kind, frame))
      publisher.publish(kind, frame);
    else
      ROS_WARN_THROTTLE(10.0, "openni2_camera_lite: no frame for %d ms", config.wait_timeout_ms);
    ros::spinOnce();
  }
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "openni2_camera_lite");
  try
  {
    if (Openni2Device::listDevices().empty())
      throw DeviceError("no OpenNI2 device found. Is the ASUS Xtion / Kinect plugged in "
                        "(lsusb), powered, and readable by this user (udev rules)?");
    ros::NodeHandle nh, pnh("~");
    const DriverConfig config = readDriverConfig(pnh);
    ROS_INFO_STREAM("openni2_camera_lite: " << describe(config));
    Openni2Device device(config);
    ROS_INFO_STREAM("openni2_camera_lite: streaming from " << device.description());
    FramePublisher publisher(nh, config, device.colorIntrinsics(), device.depthIntrinsics(),
                             device.registered());
    streamUntilShutdown(device, publisher, config);
  }
  catch (const DeviceError& e)
  {
    ROS_FATAL_STREAM("openni2_camera_lite: " << e.what());
    return 1;
  }
  return 0;
}
