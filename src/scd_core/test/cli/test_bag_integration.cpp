// build_octree's bag reader on bags written here with rosbag_storage: clouds and depth images
// placed by /tf + /tf_static, and every kind of frame it must skip (no tf, no camera_info,
// unreadable) counted, not integrated.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/time.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include "bag_integration.h"

namespace sb = spatial_change_detection::builder;

namespace
{
geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, double t_s,
                                          double z_m)
{
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = ros::Time(t_s);
  t.child_frame_id = child;
  t.transform.translation.z = z_m;
  t.transform.rotation.w = 1.;
  return t;
}

/** world -> camera_link 1 m up (static); camera_link -> camera (identity) known for t in [10, 12] s. */
void writeTf(rosbag::Bag& bag)
{
  tf2_msgs::TFMessage st;
  st.transforms.push_back(transform("world", "camera_link", 10., 1.));
  bag.write("/tf_static", ros::Time(10.), st);
  for (double t_s : { 10., 12. })
  {
    tf2_msgs::TFMessage dyn;
    dyn.transforms.push_back(transform("camera_link", "camera", t_s, 0.));
    bag.write("/tf", ros::Time(t_s), dyn);
  }
}

/** A wall x = 1 m, y and z in [-0.2, 0.2] m, as XYZ FLOAT32 (without z if drop_z). */
sensor_msgs::PointCloud2 wall(const std::string& frame, double t_s, bool drop_z = false)
{
  sensor_msgs::PointCloud2 c;
  c.header.frame_id = frame;
  c.header.stamp = ros::Time(t_s);
  for (const char* name : { "x", "y", "z" })
  {
    if (drop_z && std::string(name) == "z")
      break;
    sensor_msgs::PointField f;
    f.name = name;
    f.offset = std::uint32_t(4 * c.fields.size());
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    c.fields.push_back(f);
  }
  c.point_step = 12;
  for (float y = -0.2f; y <= 0.2f; y += 0.02f)
    for (float z = -0.2f; z <= 0.2f; z += 0.02f)
    {
      const float p[3] = { 1.f, y, z };
      const auto* b = reinterpret_cast<const std::uint8_t*>(p);
      c.data.insert(c.data.end(), b, b + 12);
      ++c.width;
    }
  c.height = 1;
  c.row_step = c.width * c.point_step;
  return c;
}

/** A 4 x 4 depth image 1 m away (16UC1 [mm], 32FC1 [m], or an encoding the reader refuses). */
sensor_msgs::Image depth(double t_s, const std::string& encoding)
{
  sensor_msgs::Image img;
  img.header.frame_id = "camera";
  img.header.stamp = ros::Time(t_s);
  img.width = img.height = 4;
  img.encoding = encoding;
  if (encoding == "32FC1")
  {
    const std::vector<float> px(16, 1.f);
    const auto* b = reinterpret_cast<const std::uint8_t*>(px.data());
    img.data.assign(b, b + 64);
    img.step = 16;
  }
  else
  {
    const std::vector<std::uint16_t> px(16, 1000);
    const auto* b = reinterpret_cast<const std::uint8_t*>(px.data());
    img.data.assign(b, b + 32);
    img.step = 8;
  }
  return img;
}

sensor_msgs::CameraInfo info(double t_s)
{
  sensor_msgs::CameraInfo ci;
  ci.header.frame_id = "camera";
  ci.header.stamp = ros::Time(t_s);
  ci.width = ci.height = 4;
  ci.K = { 2., 0., 1.5, 0., 2., 1.5, 0., 0., 1. };
  return ci;
}

class BagIntegration : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ros::Time::init();
    path_ = ::testing::TempDir() + "scd_bag_integration_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".bag";
  }
  void TearDown() override { std::remove(path_.c_str()); }

  sb::BagStats integrate(sb::BagSourceOptions o, std::size_t* calls = nullptr, std::size_t* last_total = nullptr)
  {
    o.bag_path = path_;
    sb::IntegratorConfig c;
    c.resolution_m = 0.05;
    integrator_ = std::make_unique<sb::FastIntegrator>(c);
    tree_ = integrator_->makeTree();
    return sb::integrateBag(o, *integrator_, *tree_, [&](std::size_t done, std::size_t total) {
      if (calls)
        *calls = done;
      if (last_total)
        *last_total = total;
    });
  }
  bool occupied(double x, double y, double z) const
  {
    const octomap::OcTreeNode* n = tree_->search(x, y, z);
    return n && tree_->isNodeOccupied(n);
  }
  bool free(double x, double y, double z) const
  {
    const octomap::OcTreeNode* n = tree_->search(x, y, z);
    return n && !tree_->isNodeOccupied(n);
  }

  std::string path_;
  std::unique_ptr<sb::FastIntegrator> integrator_;
  std::unique_ptr<octomap::OcTree> tree_;
};
}  // namespace

TEST_F(BagIntegration, CloudsArePlacedByTfAndUnplaceableOnesCounted)
{
  {
    rosbag::Bag bag(path_, rosbag::bagmode::Write);
    writeTf(bag);
    bag.write("/cloud", ros::Time(10.5), wall("camera", 10.5));
    bag.write("/cloud", ros::Time(11.5), wall("camera", 11.5));
    bag.write("/cloud", ros::Time(11.6), wall("camera", 11.6, true));  // no z field
    bag.write("/cloud", ros::Time(11.7), wall("nowhere", 11.7));      // frame not in tf
    bag.write("/cloud", ros::Time(50.), wall("camera", 50.));         // after the last tf
    bag.write("/other", ros::Time(11.), wall("camera", 11.));         // not the cloud topic
  }
  sb::BagSourceOptions o;
  o.cloud_topic = "/cloud";
  std::size_t calls = 0, total = 0;
  const sb::BagStats s = integrate(o, &calls, &total);
  EXPECT_EQ(s.frames, 5u);
  EXPECT_EQ(s.integrated, 2u);
  EXPECT_EQ(s.bad, 1u);
  EXPECT_EQ(s.no_tf, 2u);
  EXPECT_EQ(s.no_info, 0u);
  EXPECT_EQ(calls, 5u);
  EXPECT_EQ(total, 5u);
  // The wall sits 1 m ahead of a camera 1 m above the world origin; the rays to it are free.
  EXPECT_TRUE(occupied(1.0, 0.0, 1.0));
  EXPECT_TRUE(free(0.5, 0.0, 1.0));
  EXPECT_FALSE(occupied(1.0, 0.0, 0.0));
}

TEST_F(BagIntegration, DepthImagesNeedCameraInfoAndAKnownEncoding)
{
  {
    rosbag::Bag bag(path_, rosbag::bagmode::Write);
    writeTf(bag);
    const sb::BagSourceOptions defaults;
    bag.write(defaults.depth_topic, ros::Time(10.2), depth(10.2, "16UC1"));  // before any camera_info
    bag.write(defaults.info_topic, ros::Time(10.3), info(10.3));
    bag.write(defaults.depth_topic, ros::Time(10.5), depth(10.5, "16UC1"));
    bag.write(defaults.depth_topic, ros::Time(10.6), depth(10.6, "8UC1"));
    bag.write(defaults.depth_topic, ros::Time(10.7), depth(10.7, "32FC1"));
  }
  const sb::BagStats s = integrate(sb::BagSourceOptions());
  EXPECT_EQ(s.frames, 4u);
  EXPECT_EQ(s.integrated, 2u);
  EXPECT_EQ(s.no_info, 1u);
  EXPECT_EQ(s.bad, 1u);
  EXPECT_EQ(s.no_tf, 0u);
  // Pixel (3, 3): x = y = (3 - 1.5) / 2 = 0.75 m at z = 1 m in the optical frame, 1 m up.
  EXPECT_TRUE(occupied(0.75, 0.75, 2.0));
  EXPECT_TRUE(free(0.375, 0.375, 1.5));
}

TEST_F(BagIntegration, AMissingOrCorruptBagIsAnErrorNamingTheFile)
{
  for (bool create : { false, true })
  {
    if (create)
      std::ofstream(path_) << "not a bag\n";
    try
    {
      integrate(sb::BagSourceOptions());
      ADD_FAILURE() << "no error for " << path_;
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find("cannot read bag '" + path_ + "'"), std::string::npos) << e.what();
    }
  }
}
