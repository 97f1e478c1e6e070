// The CameraInfo a stream publishes: the calibration when it fits the stream, else the device's
// intrinsics. No master needed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "openni2_camera_lite/camera_info.h"

using namespace openni2_camera_lite;

namespace
{
Intrinsics xtionVga()
{
  const double deg = M_PI / 180.0;
  return intrinsicsFromFov(640, 480, 58.0 * deg, 45.0 * deg);
}

sensor_msgs::CameraInfo calibration(int width_px, int height_px, double f_px)
{
  sensor_msgs::CameraInfo c;
  c.width = width_px;
  c.height = height_px;
  c.distortion_model = "plumb_bob";
  c.D = { 0.1, -0.2, 0.001, 0.002, 0.0 };
  c.K = { f_px, 0, 321.0, 0, f_px, 242.0, 0, 0, 1 };
  c.P = { f_px, 0, 321.0, 0, 0, f_px, 242.0, 0, 0, 0, 1, 0 };
  return c;
}
}  // namespace

TEST(ToCameraInfo, IsTheUndistortedPinholeOfTheIntrinsics)
{
  const Intrinsics in = xtionVga();
  const sensor_msgs::CameraInfo info = toCameraInfo(in);
  EXPECT_EQ(info.width, 640u);
  EXPECT_EQ(info.height, 480u);
  EXPECT_EQ(info.distortion_model, "plumb_bob");
  ASSERT_EQ(info.D.size(), 5u);
  for (double d : info.D)
    EXPECT_EQ(d, 0.0);
  EXPECT_DOUBLE_EQ(info.K[0], in.fx);
  EXPECT_DOUBLE_EQ(info.K[4], in.fy);
  EXPECT_DOUBLE_EQ(info.K[2], 319.5);
  EXPECT_DOUBLE_EQ(info.K[5], 239.5);
  EXPECT_DOUBLE_EQ(info.P[0], in.fx);
  EXPECT_DOUBLE_EQ(info.P[3], 0.0);  // no baseline: a monocular camera
  EXPECT_DOUBLE_EQ(info.R[0] * info.R[4] * info.R[8], 1.0);
}

TEST(ChooseCameraInfo, WithoutCalibrationUsesTheDeviceIntrinsics)
{
  const CameraInfoChoice choice = chooseCameraInfo(sensor_msgs::CameraInfo(), xtionVga());
  EXPECT_FALSE(choice.calibrated);
  EXPECT_DOUBLE_EQ(choice.info.K[0], xtionVga().fx);
  EXPECT_NE(choice.reason.find("no calibration"), std::string::npos) << choice.reason;
}

TEST(ChooseCameraInfo, UsesACalibrationOfTheStreamedSizeAsItIs)
{
  const CameraInfoChoice choice = chooseCameraInfo(calibration(640, 480, 570.0), xtionVga());
  EXPECT_TRUE(choice.calibrated);
  EXPECT_DOUBLE_EQ(choice.info.K[0], 570.0);
  EXPECT_DOUBLE_EQ(choice.info.K[2], 321.0);
  ASSERT_EQ(choice.info.D.size(), 5u);
  EXPECT_DOUBLE_EQ(choice.info.D[0], 0.1);
}

TEST(ChooseCameraInfo, RejectsACalibrationOfAnotherSizeAndSaysSo)
{
  const CameraInfoChoice choice = chooseCameraInfo(calibration(320, 240, 285.0), xtionVga());
  EXPECT_FALSE(choice.calibrated);
  EXPECT_DOUBLE_EQ(choice.info.K[0], xtionVga().fx);
  EXPECT_NE(choice.reason.find("320x240"), std::string::npos) << choice.reason;
  EXPECT_NE(choice.reason.find("640x480"), std::string::npos) << choice.reason;
}

TEST(ChooseCameraInfo, RejectsANegativeFocalLength)
{
  EXPECT_FALSE(chooseCameraInfo(calibration(640, 480, -570.0), xtionVga()).calibrated);
}
