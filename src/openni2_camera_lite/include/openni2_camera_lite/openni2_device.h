// A thin RAII wrapper of one OpenNI2 device streaming depth (1 mm) and RGB888. ROS-free.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "openni2_camera_lite/driver_config.h"

namespace openni2_camera_lite
{
/// Raised when OpenNI2 cannot initialise, no device is present, or a stream cannot be set up;
/// what() is a message meant for the user (what failed and what to check).
class DeviceError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// One image as delivered by the device: tightly packed rows.
struct Frame
{
  int width_px = 0, height_px = 0;
  int bytes_per_pixel = 0;        ///< 2 for depth (uint16 mm), 3 for rgb8
  uint64_t device_time_us = 0;    ///< device clock [us]
  std::vector<uint8_t> data;
};

/// Which stream a frame came from.
enum class StreamKind
{
  Depth,
  Color
};

class Openni2Device
{
public:
  /// Initialise OpenNI2, open the device and start the streams. Throws DeviceError.
  explicit Openni2Device(const DriverConfig& config);
  ~Openni2Device();
  Openni2Device(const Openni2Device&) = delete;
  Openni2Device& operator=(const Openni2Device&) = delete;

  /// URIs of the devices OpenNI2 can see (initialises OpenNI2 if needed). Throws DeviceError.
  static std::vector<std::string> listDevices();

  /// Wait up to timeout_ms for a frame of any stream; false on timeout. Throws DeviceError
  /// when a ready stream cannot be read.
  bool waitFrame(int timeout_ms, StreamKind& kind, Frame& frame);

  /// Intrinsics of the depth (or, registered, RGB) image from the device's fields of view.
  Intrinsics depthIntrinsics() const;
  Intrinsics colorIntrinsics() const;

  /// Device name and vendor, for the log.
  std::string description() const;

  /// True when hardware depth-to-colour registration is on.
  bool registered() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace openni2_camera_lite
