// Node test of octree_builder_node (launched by octree_builder_node.test).
#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <octomap_compat_msgs/Octomap.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_srvs/Empty.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include "spatial_change_detection/octomap_conversions.h"

namespace
{
/** A wall 2 m in front of the camera (x forward in camera_link), 1 m x 1 m, in frame. */
sensor_msgs::PointCloud2 wallCloud(const std::string& frame)
{
  sensor_msgs::PointCloud2 c;
  c.header.frame_id = frame;
  c.header.stamp = ros::Time::now();
  sensor_msgs::PointCloud2Modifier mod(c);
  mod.setPointCloud2FieldsByString(1, "xyz");
  const int n = 101;
  mod.resize(n * n);
  sensor_msgs::PointCloud2Iterator<float> x(c, "x"), y(c, "y"), z(c, "z");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j, ++x, ++y, ++z)
    {
      *x = 2.0f;
      *y = -0.5f + 0.01f * i;
      *z = -0.5f + 0.01f * j;
    }
  return c;
}

class BuilderNodeTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("test_cloud", 10);
    map_sub_ = nh_.subscribe("octomap_binary", 5, &BuilderNodeTest::onMap, this);
    log_sub_ = nh_.subscribe("/rosout", 100, &BuilderNodeTest::onLog, this);
    ASSERT_TRUE(ros::service::waitForService("/octree_builder/reset", ros::Duration(20)));
    for (int i = 0; i < 100 && cloud_pub_.getNumSubscribers() == 0; ++i)
      ros::Duration(0.05).sleep();
    ASSERT_GT(cloud_pub_.getNumSubscribers(), 0u);
  }
  void onMap(const octomap_compat_msgs::Octomap& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = msg;
    ++maps_;
  }
  void onLog(const rosgraph_msgs::Log& log)
  {
    if (log.level == rosgraph_msgs::Log::WARN && log.name.find("octree_builder") != std::string::npos &&
        log.msg.find("dropped") != std::string::npos)
      drop_warning_ = true;
  }
  /** Waits for a map with an occupied voxel at p (world). */
  std::unique_ptr<octomap::OcTree> waitForMapOccupiedAt(const octomap::point3d& p)
  {
    for (int i = 0; i < 200; ++i)
    {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        std::string error;
        auto tree = maps_ ? spatial_change_detection::msgToOcTree(latest_, &error) : nullptr;
        octomap::OcTreeNode* n = tree ? tree->search(p) : nullptr;
        if (n && tree->isNodeOccupied(n))
          return tree;
      }
      ros::Duration(0.05).sleep();
    }
    return nullptr;
  }

  ros::NodeHandle nh_;
  ros::Publisher cloud_pub_;
  ros::Subscriber map_sub_, log_sub_;
  std::mutex mutex_;
  octomap_compat_msgs::Octomap latest_;
  int maps_ = 0;
  std::atomic<bool> drop_warning_{ false };
};
}  // namespace

TEST_F(BuilderNodeTest, CloudsWithoutTransformAreDroppedWithAWarningAndTheNodeKeepsRunning)
{
  for (int i = 0; i < 10; ++i)
  {
    cloud_pub_.publish(wallCloud("frame_without_tf"));
    ros::Duration(0.05).sleep();
  }
  for (int i = 0; i < 100 && !drop_warning_; ++i)
    ros::Duration(0.05).sleep();
  EXPECT_TRUE(drop_warning_) << "no WARN about dropped clouds on /rosout";
  std_srvs::Empty reset;
  EXPECT_TRUE(ros::service::call("/octree_builder/reset", reset)) << "the node died";
}

TEST_F(BuilderNodeTest, CloudWithTransformGivesOccupiedWallAndFreeSpaceInFront)
{
  cloud_pub_.publish(wallCloud("camera_link"));
  auto tree = waitForMapOccupiedAt(octomap::point3d(2.0f, 0.f, 1.f));  // camera at z = 1 m
  ASSERT_NE(tree, nullptr) << "no map with the wall arrived";
  EXPECT_DOUBLE_EQ(tree->getResolution(), 0.05);
  octomap::OcTreeNode* front = tree->search(1.0, 0.0, 1.0);
  ASSERT_NE(front, nullptr);
  EXPECT_FALSE(tree->isNodeOccupied(front));
  EXPECT_EQ(tree->search(2.5, 0.0, 1.0), nullptr) << "behind the wall must be unknown";
  EXPECT_EQ(latest_.header.frame_id, "world");
}

TEST_F(BuilderNodeTest, SaveWritesAFileLiboctomapLoads)
{
  cloud_pub_.publish(wallCloud("camera_link"));
  ASSERT_NE(waitForMapOccupiedAt(octomap::point3d(2.0f, 0.f, 1.f)), nullptr);
  const std::string path = "/tmp/scd_builder_rostest_" + std::to_string(getpid()) + ".bt";
  ros::param::set("/octree_builder/save_path", path);
  std_srvs::Trigger save;
  ASSERT_TRUE(ros::service::call("/octree_builder/save", save));
  ASSERT_TRUE(save.response.success) << save.response.message;
  octomap::OcTree loaded(0.1);
  ASSERT_TRUE(loaded.readBinary(path));
  EXPECT_DOUBLE_EQ(loaded.getResolution(), 0.05);
  octomap::OcTreeNode* n = loaded.search(2.0, 0.0, 1.0);
  ASSERT_NE(n, nullptr);
  EXPECT_TRUE(loaded.isNodeOccupied(n));
  std::remove(path.c_str());

  ros::param::set("/octree_builder/save_path", std::string("/tmp/no_extension"));
  ASSERT_TRUE(ros::service::call("/octree_builder/save", save));
  EXPECT_FALSE(save.response.success) << "a path without .bt/.ot must be refused";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "octree_builder_node_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  tf2_ros::StaticTransformBroadcaster tf;
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = "world";
  t.child_frame_id = "camera_link";
  t.transform.translation.z = 1.0;
  t.transform.rotation.w = 1.0;
  tf.sendTransform(t);
  return RUN_ALL_TESTS();
}
