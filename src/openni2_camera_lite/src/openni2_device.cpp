#include "openni2_camera_lite/openni2_device.h"

#include <OpenNI.h>

#include <cstring>

namespace openni2_camera_lite
{
namespace
{
std::string lastError()
{
  const char* e = openni::OpenNI::getExtendedError();
  return (e && *e) ? std::string(e) : std::string("no details from OpenNI2");
}

void initialiseOpenni()
{
  // initialize() is reference counted by OpenNI2; every successful call is paired with the
  // shutdown() in ~Impl or listDevices().
  if (openni::OpenNI::initialize() != openni::STATUS_OK)
    throw DeviceError("OpenNI2 failed to initialise: " + lastError() +
                      " (are the OpenNI2 drivers installed? Debian: libopenni2-0)");
}

void setMode(openni::VideoStream& stream, const DriverConfig& c, openni::PixelFormat format,
             const char* name)
{
  openni::VideoMode mode = stream.getVideoMode();
  mode.setResolution(c.width_px, c.height_px);
  mode.setFps(c.fps_hz);
  mode.setPixelFormat(format);
  if (stream.setVideoMode(mode) != openni::STATUS_OK)
    throw DeviceError(std::string("the device does not support ") + name + " at " +
                      std::to_string(c.width_px) + "x" + std::to_string(c.height_px) + "@" +
                      std::to_string(c.fps_hz) + " Hz: " + lastError());
}
}  // namespace

struct Openni2Device::Impl
{
  openni::Device device;
  openni::VideoStream depth, color;
  bool has_color = false, is_registered = false;

  ~Impl()
  {
    depth.stop();
    color.stop();
    depth.destroy();
    color.destroy();
    device.close();
    openni::OpenNI::shutdown();
  }
};

std::vector<std::string> Openni2Device::listDevices()
{
  initialiseOpenni();
  openni::Array<openni::DeviceInfo> list;
  openni::OpenNI::enumerateDevices(&list);
  std::vector<std::string> uris;
  for (int i = 0; i < list.getSize(); ++i)
    uris.emplace_back(list[i].getUri());
  openni::OpenNI::shutdown();
  return uris;
}

Openni2Device::Openni2Device(const DriverConfig& config)
{
  const std::string invalid = config.validate();
  if (!invalid.empty())
    throw DeviceError("bad driver configuration: " + invalid);
  if (listDevices().empty())
    throw DeviceError("no OpenNI2 device found. Is the ASUS Xtion / Kinect plugged in (lsusb), "
                      "powered, and readable by this user (udev rules)?");
  initialiseOpenni();
  impl_ = std::make_unique<Impl>();
  const char* uri = config.device_uri.empty() ? openni::ANY_DEVICE : config.device_uri.c_str();
  if (impl_->device.open(uri) != openni::STATUS_OK)
    throw DeviceError("cannot open OpenNI2 device '" + config.device_uri + "': " + lastError());
  if (impl_->depth.create(impl_->device, openni::SENSOR_DEPTH) != openni::STATUS_OK)
    throw DeviceError("the device has no depth stream: " + lastError());
  setMode(impl_->depth, config, openni::PIXEL_FORMAT_DEPTH_1_MM, "depth");
  if (config.color_enabled)
  {
    if (impl_->color.create(impl_->device, openni::SENSOR_COLOR) != openni::STATUS_OK)
      throw DeviceError("the device has no colour stream: " + lastError());
    setMode(impl_->color, config, openni::PIXEL_FORMAT_RGB888, "colour");
    impl_->has_color = true;
  }
  if (config.depth_registration)
  {
    if (!impl_->device.isImageRegistrationModeSupported(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR))
      throw DeviceError("the device cannot register depth to colour in hardware; "
                        "set depth_registration false");
    impl_->device.setImageRegistrationMode(openni::IMAGE_REGISTRATION_DEPTH_TO_COLOR);
    impl_->is_registered = true;
  }
  if (impl_->has_color)
    impl_->device.setDepthColorSyncEnabled(true);
  if (impl_->depth.start() != openni::STATUS_OK ||
      (impl_->has_color && impl_->color.start() != openni::STATUS_OK))
    throw DeviceError("cannot start the streams: " + lastError());
}

Openni2Device::~Openni2Device() = default;

bool Openni2Device::waitFrame(int timeout_ms, StreamKind& kind, Frame& frame)
{
  openni::VideoStream* streams[] = { &impl_->depth, &impl_->color };
  int ready = -1;
  const int n = impl_->has_color ? 2 : 1;
  if (openni::OpenNI::waitForAnyStream(streams, n, &ready, timeout_ms) != openni::STATUS_OK)
    return false;
  openni::VideoFrameRef ref;
  if (streams[ready]->readFrame(&ref) != openni::STATUS_OK)
    throw DeviceError("cannot read a frame: " + lastError());
  kind = ready == 0 ? StreamKind::Depth : StreamKind::Color;
  frame.width_px = ref.getWidth();
  frame.height_px = ref.getHeight();
  frame.bytes_per_pixel = kind == StreamKind::Depth ? 2 : 3;
  frame.device_time_us = ref.getTimestamp();
  const size_t row = static_cast<size_t>(frame.width_px) * frame.bytes_per_pixel;
  frame.data.resize(row * frame.height_px);
  // The device may pad rows (stride > width * bpp); copy row by row into a packed image.
  const auto* src = static_cast<const uint8_t*>(ref.getData());
  for (int y = 0; y < frame.height_px; ++y)
    std::memcpy(&frame.data[y * row], src + static_cast<size_t>(y) * ref.getStrideInBytes(), row);
  return true;
}

Intrinsics Openni2Device::depthIntrinsics() const
{
  const openni::VideoMode m = impl_->depth.getVideoMode();
  return intrinsicsFromFov(m.getResolutionX(), m.getResolutionY(),
                           impl_->depth.getHorizontalFieldOfView(),
                           impl_->depth.getVerticalFieldOfView());
}

Intrinsics Openni2Device::colorIntrinsics() const
{
  if (!impl_->has_color)
    return depthIntrinsics();
  const openni::VideoMode m = impl_->color.getVideoMode();
  return intrinsicsFromFov(m.getResolutionX(), m.getResolutionY(),
                           impl_->color.getHorizontalFieldOfView(),
                           impl_->color.getVerticalFieldOfView());
}

std::string Openni2Device::description() const
{
  const openni::DeviceInfo& info = impl_->device.getDeviceInfo();
  return std::string(info.getVendor()) + " " + info.getName() + " (" + info.getUri() + ")";
}

bool Openni2Device::registered() const
{
  return impl_->is_registered;
}

}  // namespace openni2_camera_lite
