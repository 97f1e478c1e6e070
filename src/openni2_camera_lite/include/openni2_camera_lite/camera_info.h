// sensor_msgs/CameraInfo of a stream: a calibration (from camera_info_manager) when it fits the
// streamed image, else the device's own intrinsics. Needs sensor_msgs, no master.
#pragma once

#include <sensor_msgs/CameraInfo.h>

#include <string>

#include "openni2_camera_lite/driver_config.h"

namespace openni2_camera_lite
{
/// CameraInfo of undistorted pinhole intrinsics: plumb_bob with D = 0, R = I; header left empty.
sensor_msgs::CameraInfo toCameraInfo(const Intrinsics& intrinsics);

/// Which CameraInfo a stream publishes, and why.
struct CameraInfoChoice
{
  sensor_msgs::CameraInfo info;
  bool calibrated = false;  ///< true: the calibration; false: the device's intrinsics
  std::string reason;       ///< one line for the log
};

/// The calibration when it has a focal length (K[0] > 0, as camera_info_manager's isCalibrated)
/// and the size of the streamed image, otherwise toCameraInfo(device). A calibration of another
/// size is not scaled: a wrong K silently bends every point cloud, so the reason says to
/// recalibrate at this resolution.
CameraInfoChoice chooseCameraInfo(const sensor_msgs::CameraInfo& calibration, const Intrinsics& device);

}  // namespace openni2_camera_lite
