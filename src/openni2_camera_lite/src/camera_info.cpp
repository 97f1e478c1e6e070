#include "openni2_camera_lite/camera_info.h"

#include <algorithm>

namespace openni2_camera_lite
{
sensor_msgs::CameraInfo toCameraInfo(const Intrinsics& in)
{
  sensor_msgs::CameraInfo info;
  info.width = in.width_px;
  info.height = in.height_px;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);  // OpenNI2 delivers undistorted images
  const auto k = in.k();
  const auto p = in.p();
  std::copy(k.begin(), k.end(), info.K.begin());
  std::copy(p.begin(), p.end(), info.P.begin());
  info.R = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  return info;
}

CameraInfoChoice chooseCameraInfo(const sensor_msgs::CameraInfo& calibration, const Intrinsics& device)
{
  const std::string size = std::to_string(device.width_px) + "x" + std::to_string(device.height_px);
  CameraInfoChoice choice;
  if (!(calibration.K[0] > 0.0))
  {
    choice.info = toCameraInfo(device);
    choice.reason = "no calibration: intrinsics from the device's fields of view at " + size;
    return choice;
  }
  if (static_cast<int>(calibration.width) != device.width_px ||
      static_cast<int>(calibration.height) != device.height_px)
  {
    choice.info = toCameraInfo(device);
    choice.reason = "the calibration is for " + std::to_string(calibration.width) + "x" +
                    std::to_string(calibration.height) + " but the stream is " + size +
                    ": using the device's intrinsics (calibrate at this resolution)";
    return choice;
  }
  choice.info = calibration;
  choice.calibrated = true;
  choice.reason = "calibrated " + size;
  return choice;
}

}  // namespace openni2_camera_lite
