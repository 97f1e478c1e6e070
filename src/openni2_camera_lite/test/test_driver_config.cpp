// Driver configuration checks and the intrinsics published in camera_info.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "openni2_camera_lite/driver_config.h"

using openni2_camera_lite::DriverConfig;
using openni2_camera_lite::intrinsicsFromFov;

TEST(DriverConfig, DefaultsAreValidVga)
{
  DriverConfig c;
  EXPECT_EQ(c.validate(), "");
  EXPECT_EQ(c.width_px, 640);
  EXPECT_TRUE(c.depth_registration);
}

TEST(DriverConfig, RejectsUnsupportedModesWithTheFieldName)
{
  DriverConfig c;
  c.width_px = 800;
  EXPECT_NE(c.validate().find("640x480 or 320x240"), std::string::npos);
  c = DriverConfig();
  c.fps_hz = 25;
  EXPECT_NE(c.validate().find("fps_hz"), std::string::npos);
  c = DriverConfig();
  c.rgb_frame_id.clear();
  EXPECT_NE(c.validate().find("frame_id"), std::string::npos);
}

TEST(DriverConfig, ImageFramesMustBeOpticalFrames)
{
  DriverConfig c;
  c.depth_frame_id = "camera_link";  // x forward: depth images in it would be rotated 90 degrees
  EXPECT_NE(c.validate().find("_optical_frame"), std::string::npos);
  c = DriverConfig();
  c.rgb_frame_id = "xtion_rgb_optical_frame";
  EXPECT_EQ(c.validate(), "");
  EXPECT_FALSE(openni2_camera_lite::isOpticalFrameName("_optical_frame"));
  EXPECT_FALSE(openni2_camera_lite::isOpticalFrameName("camera_optical_frame_x"));
}

TEST(Intrinsics, XtionFieldOfViewGivesTheKnownFocalLength)
{
  const double deg = M_PI / 180.0;
  const auto in = intrinsicsFromFov(640, 480, 58.0 * deg, 45.0 * deg);
  EXPECT_NEAR(in.fx, 577.3, 0.1);  // openni2_camera reports ~570-580 px for the Xtion
  EXPECT_NEAR(in.fy, 579.4, 0.1);
  EXPECT_DOUBLE_EQ(in.cx, 319.5);
  EXPECT_DOUBLE_EQ(in.cy, 239.5);
  const auto k = in.k();
  EXPECT_DOUBLE_EQ(k[0], in.fx);
  EXPECT_DOUBLE_EQ(k[2], in.cx);
  EXPECT_DOUBLE_EQ(k[8], 1.0);
  EXPECT_DOUBLE_EQ(in.p()[6], in.cy);
}

TEST(Intrinsics, RejectsImpossibleInput)
{
  EXPECT_THROW(intrinsicsFromFov(0, 480, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(intrinsicsFromFov(640, 480, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(intrinsicsFromFov(640, 480, 1.0, M_PI), std::invalid_argument);
}
