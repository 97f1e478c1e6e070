// Node test (delta_copy.test): the detector's copy of the target map, kept from
// octree_builder_node's octomap_delta by the detector's own DeltaFeed, equals the builder's
// octomap_full of the same publication node for node, after every delta; a malformed delta is
// refused and the copy stays.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <octomap_compat_msgs/Octomap.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include "../src/node/delta_feed.h"
#include "scd_core/octree_delta.h"
#include "spatial_change_detection/octomap_conversions.h"

namespace scd = spatial_change_detection;

namespace
{
/// A wall 1.5 m ahead of the camera and a box in front of it at `box_y` [m] (camera frame: x ahead).
sensor_msgs::PointCloud2 sceneCloud(float box_y)
{
  sensor_msgs::PointCloud2 c;
  c.header.frame_id = "test_camera";
  c.header.stamp = ros::Time::now();
  sensor_msgs::PointCloud2Modifier mod(c);
  mod.setPointCloud2FieldsByString(1, "xyz");
  std::vector<std::array<float, 3>> points;
  for (int i = 0; i <= 50; ++i)
    for (int j = 0; j <= 50; ++j)
      points.push_back({ 1.5f, -0.5f + 0.02f * i, -0.5f + 0.02f * j });
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 15; ++j)
      points.push_back({ 0.9f, box_y + 0.02f * i, -0.5f + 0.02f * j });
  mod.resize(points.size());
  sensor_msgs::PointCloud2Iterator<float> x(c, "x"), y(c, "y"), z(c, "z");
  for (const auto& p : points)
  {
    *x = p[0];
    *y = p[1];
    *z = p[2];
    ++x, ++y, ++z;
  }
  return c;
}

struct FullMaps
{
  std::map<ros::Time, std::unique_ptr<octomap::OcTree>> by_stamp;
  std::map<ros::Time, std_msgs::Header> headers;
  void callback(const octomap_compat_msgs::Octomap& msg)
  {
    if (msg.data.empty())
      return;  // the latched map of a builder that has integrated nothing yet
    std::string error;
    std::unique_ptr<octomap::OcTree> tree = scd::msgToOcTree(msg, &error);
    ASSERT_TRUE(tree) << error;
    by_stamp[msg.header.stamp] = std::move(tree);
    headers[msg.header.stamp] = msg.header;
  }
};
}  // namespace

TEST(DeltaCopy, EqualsTheBuildersMapAfterEveryDelta)
{
  ros::NodeHandle nh;
  ros::Publisher cloud_pub = nh.advertise<sensor_msgs::PointCloud2>("test_cloud", 5);
  FullMaps full;
  ros::Subscriber full_sub = nh.subscribe("octomap_full", 50, &FullMaps::callback, &full);
  scd::DeltaFeed feed(nh, "octomap_delta");
  for (int i = 0; i < 200 && cloud_pub.getNumSubscribers() == 0; ++i)
    ros::Duration(0.05).sleep();
  ASSERT_GT(cloud_pub.getNumSubscribers(), 0u);
  ros::Duration(1.0).sleep();  // the builder sees the delta and map subscribers

  std::unique_ptr<octomap::OcTree> copy;
  std::uint64_t sequence = 0;
  std_msgs::Header header;
  std::vector<scd::BoundingBox> boxes;
  std::map<ros::Time, std::unique_ptr<octomap::OcTree>> unchecked;  // copies whose map has not come yet
  std::size_t checked = 0, applied = 0;
  const float places[] = { -0.3f, 0.1f, -0.1f, 0.3f };
  for (int step = 0; step < 48 || (!unchecked.empty() && step < 80); ++step)
  {
    if (step < 48)
      cloud_pub.publish(sceneCloud(places[step / 12]));
    ros::Duration(0.1).sleep();
    ros::spinOnce();
    if (!copy)
    {
      // The base: a full map whose delta gives its sequence (not the first, `full`, publication's).
      for (auto& [stamp, tree] : full.by_stamp)
        if (feed.sequenceOf(full.headers[stamp]) > 1)
        {
          sequence = feed.sequenceOf(full.headers[stamp]);
          header = full.headers[stamp];
          copy = std::make_unique<octomap::OcTree>(*tree);
          break;
        }
      continue;
    }
    const std::uint64_t before = sequence;
    ASSERT_TRUE(feed.advance(copy.get(), &sequence, &header, &boxes)) << "at sequence " << sequence;
    applied += sequence - before;
    if (sequence != before)
      unchecked[header.stamp] = std::make_unique<octomap::OcTree>(*copy);
    for (auto it = unchecked.begin(); it != unchecked.end();)
    {
      const auto map = full.by_stamp.find(it->first);
      if (map == full.by_stamp.end())
      {
        ++it;
        continue;
      }
      std::string difference;
      EXPECT_TRUE(scd::sameOcTree(*map->second, *it->second, &difference)) << difference;
      ++checked;
      it = unchecked.erase(it);
    }
  }
  ASSERT_TRUE(copy) << "no full map paired with a delta";
  EXPECT_TRUE(unchecked.empty()) << unchecked.size() << " copies never met their map";
  EXPECT_GE(applied, 10u);
  EXPECT_GE(checked, 10u);
  EXPECT_GT(boxes.size(), 0u);
  EXPECT_GT(copy->size(), 1000u);  // the wall and the box are in it
}

TEST(DeltaCopy, AMalformedDeltaIsRefusedAndTheCopyStays)
{
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<scd_msgs::OctomapDelta>("bad_delta", 5, true);
  scd::DeltaFeed feed(nh, "bad_delta");
  octomap::OcTree copy(0.05);
  copy.updateNode(octomap::OcTreeKey(32768, 32768, 32768), true);
  const std::size_t nodes = copy.size();
  scd_msgs::OctomapDelta bad;
  bad.changes.sequence = 8;
  bad.changes.resolution = 0.05;
  bad.changes.header.frame_id = "world";
  bad.cell_depth = 12;
  bad.keys = { 32768, 32768 };  // two components for one entry
  bad.depths = { 12 };
  bad.node_counts = { 1 };
  bad.log_odds = { 1.0f };
  bad.child_masks = { 0 };
  pub.publish(bad);
  for (int i = 0; i < 100 && !feed.heard(); ++i)
  {
    ros::Duration(0.05).sleep();
    ros::spinOnce();
  }
  ASSERT_TRUE(feed.heard());
  std::uint64_t sequence = 7;
  std_msgs::Header header;
  header.frame_id = "world";
  std::vector<scd::BoundingBox> boxes;
  EXPECT_FALSE(feed.advance(&copy, &sequence, &header, &boxes));
  EXPECT_EQ(sequence, 7u);
  EXPECT_EQ(feed.needFrom(), 8u);
  EXPECT_EQ(copy.size(), nodes);
}

TEST(DeltaCopy, OverlappingChangedBoxesMergeWhereTheUnionCostsNoMore)
{
  std::vector<scd::BoundingBox> boxes;
  // Two successive views: mostly the same space, one box.
  scd::addChangedBox(scd::BoundingBox::fromMinMax({ { 0, 0, 0 } }, { { 2, 2, 2 } }), &boxes);
  scd::addChangedBox(scd::BoundingBox::fromMinMax({ { 0.2, 0, 0 } }, { { 2.2, 2, 2 } }), &boxes);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(boxes[0].volume(), 2.2 * 2 * 2);
  // A thin box across a corner: the union would cost more than both apart.
  scd::addChangedBox(scd::BoundingBox::fromMinMax({ { 2.1, 1.9, 1.9 } }, { { 5, 2.1, 2.1 } }), &boxes);
  EXPECT_EQ(boxes.size(), 2u);
  // A box holding both: they all become it.
  scd::addChangedBox(scd::BoundingBox::fromMinMax({ { -1, -1, -1 } }, { { 6, 3, 3 } }), &boxes);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(boxes[0].volume(), 7 * 4 * 4);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "delta_copy_test");
  return RUN_ALL_TESTS();
}
