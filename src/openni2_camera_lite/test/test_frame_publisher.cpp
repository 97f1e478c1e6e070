// FramePublisher without a camera (launched by frame_publisher.test): synthetic device frames go
// out through image_transport with the camera_info camera_info_manager loaded from a YAML file
// written here, or the device's intrinsics when there is no usable calibration.
#include <gtest/gtest.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/SetCameraInfo.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <string>
#include <sys/stat.h>

#include "openni2_camera_lite/frame_publisher.h"

using namespace openni2_camera_lite;

namespace
{
const double kDeg = M_PI / 180.0;

/// A fresh directory, used as ROS_HOME so camera_info_manager's default file is under our control.
std::string freshDir()
{
  char tmpl[] = "/tmp/openni2_frame_publisher_XXXXXX";
  const char* dir = mkdtemp(tmpl);
  EXPECT_NE(dir, nullptr);
  return dir ? dir : "";
}

/// A camera_calibration_parsers YAML file with focal length f_px and distortion k1.
void writeCalibration(const std::string& path, const std::string& name, int width_px, int height_px,
                      double f_px, double k1)
{
  const std::string f = std::to_string(f_px);
  std::ofstream out(path);
  out << "image_width: " << width_px << "\nimage_height: " << height_px << "\ncamera_name: " << name
      << "\ncamera_matrix: {rows: 3, cols: 3, data: [" << f << ", 0, 321.5, 0, " << f << ", 242.5, 0, 0, 1]}"
      << "\ndistortion_model: plumb_bob"
      << "\ndistortion_coefficients: {rows: 1, cols: 5, data: [" << k1 << ", -0.1, 0.001, 0.002, 0]}"
      << "\nrectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}"
      << "\nprojection_matrix: {rows: 3, cols: 4, data: [" << f << ", 0, 321.5, 0, 0, " << f
      << ", 242.5, 0, 0, 0, 1, 0]}\n";
}

Frame syntheticFrame(StreamKind kind, uint64_t device_time_us)
{
  Frame frame;
  frame.width_px = 640;
  frame.height_px = 480;
  frame.bytes_per_pixel = kind == StreamKind::Depth ? 2 : 3;
  frame.device_time_us = device_time_us;
  frame.data.resize(640 * 480 * frame.bytes_per_pixel);
  for (size_t i = 0; i < frame.data.size(); ++i)
    frame.data[i] = static_cast<uint8_t>(i % 251);
  return frame;
}

struct Received
{
  sensor_msgs::ImageConstPtr image;
  sensor_msgs::CameraInfoConstPtr info;
};

/// Publishes frames of kind until one arrives on nh/topic through image_transport (10 s at most).
Received publishUntilReceived(ros::NodeHandle& nh, FramePublisher& publisher, StreamKind kind,
                              const std::string& topic)
{
  std::mutex mutex;
  Received got;
  image_transport::ImageTransport transport(nh);
  image_transport::CameraSubscriber sub = transport.subscribeCamera(
      topic, 5, [&](const sensor_msgs::ImageConstPtr& image, const sensor_msgs::CameraInfoConstPtr& info) {
        std::lock_guard<std::mutex> lock(mutex);
        got.image = image;
        got.info = info;
      });
  for (int i = 0; i < 200; ++i)
  {
    publisher.publish(kind, syntheticFrame(kind, 1000000 + i * 33333));
    ros::WallDuration(0.05).sleep();
    std::lock_guard<std::mutex> lock(mutex);
    if (got.image)
      return got;
  }
  ADD_FAILURE() << "nothing received on " << nh.resolveName(topic);
  return got;
}

class FramePublisherTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ros_home_ = freshDir();
    setenv("ROS_HOME", ros_home_.c_str(), 1);
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    nh_ = ros::NodeHandle(std::string("/") + test->name());  // topics of one test only
  }

  /// A config whose camera_info_url is a new calibration file (see writeCalibration) under ROS_HOME.
  DriverConfig configWithCalibration(const std::string& file, int width_px, int height_px, double f_px, double k1)
  {
    const std::string path = ros_home_ + "/" + file;
    writeCalibration(path, "openni2_rgb", width_px, height_px, f_px, k1);
    DriverConfig config;
    config.camera_info_url = "file://" + path;
    return config;
  }

  /// The file camera_info_manager loads when the URL is empty: $ROS_HOME/camera_info/<camera name>.yaml.
  void writeDefaultCalibration(double f_px)
  {
    mkdir((ros_home_ + "/camera_info").c_str(), 0755);
    writeCalibration(ros_home_ + "/camera_info/openni2_rgb.yaml", "openni2_rgb", 640, 480, f_px, 0.0);
  }

  Received registeredDepth(FramePublisher& publisher)
  {
    return publishUntilReceived(nh_, publisher, StreamKind::Depth, "depth_registered/image_raw");
  }

  std::string ros_home_;
  ros::NodeHandle nh_;
  const Intrinsics rgb_ = intrinsicsFromFov(640, 480, 62.0 * kDeg, 48.6 * kDeg);
  const Intrinsics depth_ = intrinsicsFromFov(640, 480, 58.0 * kDeg, 45.0 * kDeg);
};
}  // namespace

TEST_F(FramePublisherTest, CameraInfoUrlCalibratesRgbAndRegisteredDepth)
{
  FramePublisher publisher(nh_, configWithCalibration("xtion_rgb.yaml", 640, 480, 570.5, 0.05), rgb_, depth_, true);

  const Received depth = registeredDepth(publisher);
  ASSERT_TRUE(depth.image);
  EXPECT_EQ(depth.image->encoding, sensor_msgs::image_encodings::TYPE_16UC1);
  EXPECT_EQ(depth.image->header.frame_id, "camera_rgb_optical_frame");
  EXPECT_EQ(depth.image->step, 640u * 2);
  EXPECT_EQ(depth.image->data, syntheticFrame(StreamKind::Depth, 0).data);
  EXPECT_EQ(depth.info->header.stamp, depth.image->header.stamp);
  EXPECT_EQ(depth.info->header.frame_id, "camera_rgb_optical_frame");
  EXPECT_DOUBLE_EQ(depth.info->K[0], 570.5);
  EXPECT_DOUBLE_EQ(depth.info->K[5], 242.5);
  ASSERT_EQ(depth.info->D.size(), 5u);
  EXPECT_DOUBLE_EQ(depth.info->D[0], 0.05);

  const Received rgb = publishUntilReceived(nh_, publisher, StreamKind::Color, "rgb/image_raw");
  ASSERT_TRUE(rgb.image);
  EXPECT_EQ(rgb.image->encoding, sensor_msgs::image_encodings::RGB8);
  EXPECT_DOUBLE_EQ(rgb.info->K[0], 570.5);
}

TEST_F(FramePublisherTest, NoCalibrationFallsBackToTheDeviceIntrinsics)
{
  FramePublisher publisher(nh_, DriverConfig(), rgb_, depth_, true);
  const Received got = registeredDepth(publisher);
  ASSERT_TRUE(got.info);
  EXPECT_DOUBLE_EQ(got.info->K[0], rgb_.fx);
  EXPECT_DOUBLE_EQ(got.info->K[2], 319.5);
  for (double d : got.info->D)
    EXPECT_EQ(d, 0.0);
}

TEST_F(FramePublisherTest, EmptyUrlTakesCameraInfoManagersDefaultFile)
{
  writeDefaultCalibration(575.0);
  FramePublisher publisher(nh_, DriverConfig(), rgb_, depth_, true);
  const Received got = registeredDepth(publisher);
  ASSERT_TRUE(got.info);
  EXPECT_DOUBLE_EQ(got.info->K[0], 575.0);
}

TEST_F(FramePublisherTest, MissingOrMalformedUrlsFallBackAndTheStreamGoesOn)
{
  // A default file exists: a URL that fails must not silently pick it instead.
  writeDefaultCalibration(575.0);
  for (const std::string url : { "file://" + ros_home_ + "/does_not_exist.yaml", std::string("ftp://host/x.yaml") })
  {
    DriverConfig config;
    config.camera_info_url = url;
    FramePublisher publisher(nh_, config, rgb_, depth_, true);
    const Received got = registeredDepth(publisher);
    ASSERT_TRUE(got.info) << url;
    EXPECT_DOUBLE_EQ(got.info->K[0], rgb_.fx) << url;
  }
}

TEST_F(FramePublisherTest, CalibrationOfAnotherResolutionIsNotUsed)
{
  FramePublisher publisher(nh_, configWithCalibration("qvga.yaml", 320, 240, 285.0, 0.0), rgb_, depth_, true);
  const Received got = registeredDepth(publisher);
  ASSERT_TRUE(got.info);
  EXPECT_DOUBLE_EQ(got.info->K[0], rgb_.fx);
  EXPECT_EQ(got.info->width, 640u);
}

TEST_F(FramePublisherTest, UnregisteredDepthHasItsOwnFrameAndCalibration)
{
  const std::string path = ros_home_ + "/xtion_depth.yaml";
  writeCalibration(path, "openni2_depth", 640, 480, 580.25, 0.0);
  DriverConfig config;
  config.depth_registration = false;
  config.depth_camera_info_url = "file://" + path;
  FramePublisher publisher(nh_, config, rgb_, depth_, false);
  const Received depth = publishUntilReceived(nh_, publisher, StreamKind::Depth, "depth/image_raw");
  ASSERT_TRUE(depth.info);
  EXPECT_EQ(depth.image->header.frame_id, "camera_depth_optical_frame");
  EXPECT_DOUBLE_EQ(depth.info->K[0], 580.25);
  const Received rgb = publishUntilReceived(nh_, publisher, StreamKind::Color, "rgb/image_raw");
  ASSERT_TRUE(rgb.info);
  EXPECT_DOUBLE_EQ(rgb.info->K[0], rgb_.fx);  // no camera_info_url: the device's
}

TEST_F(FramePublisherTest, SetCameraInfoServiceChangesTheStreamAndSavesTheFile)
{
  const std::string path = ros_home_ + "/saved.yaml";
  DriverConfig config;
  config.camera_info_url = "file://" + path;  // does not exist yet: set_camera_info writes it
  FramePublisher publisher(nh_, config, rgb_, depth_, true);
  sensor_msgs::SetCameraInfo srv;
  srv.request.camera_info.width = 640;
  srv.request.camera_info.height = 480;
  srv.request.camera_info.distortion_model = "plumb_bob";
  srv.request.camera_info.D = { 0, 0, 0, 0, 0 };
  srv.request.camera_info.K = { 566.0, 0, 320.0, 0, 566.0, 240.0, 0, 0, 1 };
  srv.request.camera_info.R = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  srv.request.camera_info.P = { 566.0, 0, 320.0, 0, 0, 566.0, 240.0, 0, 0, 0, 1, 0 };
  ASSERT_TRUE(ros::service::waitForService(nh_.resolveName("rgb/set_camera_info"), ros::Duration(10.0)));
  ASSERT_TRUE(ros::service::call(nh_.resolveName("rgb/set_camera_info"), srv));
  EXPECT_TRUE(srv.response.success) << srv.response.status_message;
  const Received got = registeredDepth(publisher);
  ASSERT_TRUE(got.info);
  EXPECT_DOUBLE_EQ(got.info->K[0], 566.0);
  struct stat st;
  EXPECT_EQ(stat(path.c_str(), &st), 0) << "the calibration was not saved to " << path;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "frame_publisher_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
