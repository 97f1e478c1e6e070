#include "bag_integration.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include <ros/time.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include "scd_core/builder/depth_to_points.h"
#include "scd_core/builder/packed_cloud.h"

namespace spatial_change_detection
{
namespace builder
{
namespace
{
/** A tf buffer holding every transform of the bag (its cache spans the whole recording). */
std::unique_ptr<tf2::BufferCore> loadTf(rosbag::Bag& bag)
{
  rosbag::View all(bag);
  const double span_s = all.size() ? (all.getEndTime() - all.getBeginTime()).toSec() : 0.;
  auto buffer = std::make_unique<tf2::BufferCore>(ros::Duration(span_s + 60.));
  rosbag::View tf_view(bag, rosbag::TopicQuery(std::vector<std::string>{ "/tf", "/tf_static" }));
  for (const rosbag::MessageInstance& m : tf_view)
  {
    const auto msg = m.instantiate<tf2_msgs::TFMessage>();
    if (!msg)
      continue;
    const bool is_static = m.getTopic() == "/tf_static";
    for (const geometry_msgs::TransformStamped& t : msg->transforms)
      buffer->setTransform(t, "bag", is_static);
  }
  return buffer;
}

/** Depth image -> points in its own frame; false if the encoding is not supported. */
bool depthToPoints(const sensor_msgs::Image& img, const sensor_msgs::CameraInfo& info, int stride,
                   octomap::Pointcloud* out)
{
  PinholeIntrinsics k;
  k.width = int(img.width);
  k.height = int(img.height);
  k.fx = info.K[0];
  k.cx = info.K[2];
  k.fy = info.K[4];
  k.cy = info.K[5];
  if (img.data.size() < std::size_t(img.step) * img.height || img.is_bigendian)
    return false;
  if (img.encoding == "16UC1" || img.encoding == "mono16")
    depthMmToPoints(reinterpret_cast<const std::uint16_t*>(img.data.data()), img.step, k, stride, out);
  else if (img.encoding == "32FC1")
    depthMToPoints(reinterpret_cast<const float*>(img.data.data()), img.step, k, stride, out);
  else
    return false;
  return true;
}

class BagIntegrator
{
public:
  BagIntegrator(const BagSourceOptions& o, tf2::BufferCore& tf, FastIntegrator& integrator, octomap::OcTree& tree)
    : o_(o), tf_(tf), integrator_(integrator), tree_(tree)
  {
  }

  void handle(const rosbag::MessageInstance& m)
  {
    if (const auto info = m.instantiate<sensor_msgs::CameraInfo>())
    {
      info_ = info;
      return;
    }
    ++stats.frames;
    try
    {
      if (const auto img = m.instantiate<sensor_msgs::Image>())
        handleDepth(*img);
      else if (const auto cloud = m.instantiate<sensor_msgs::PointCloud2>())
        integrate(cloud->header,
                  [&](const octomath::Pose6D& pose) { packedCloudToPoints(packedCloudOf(*cloud), pose, &points_); });
      else
        ++stats.bad;
    }
    catch (const std::invalid_argument&)
    {
      ++stats.bad;
    }
  }

  BagStats stats;

private:
  void handleDepth(const sensor_msgs::Image& img)
  {
    if (!info_)
    {
      ++stats.no_info;
      return;
    }
    octomap::Pointcloud local;
    if (!depthToPoints(img, *info_, o_.stride, &local))
    {
      ++stats.bad;
      return;
    }
    integrate(img.header, [&](const octomath::Pose6D& pose) {
      points_ = local;
      points_.transform(pose);
    });
  }

  template <class ToWorld>
  void integrate(const std_msgs::Header& header, ToWorld to_world)
  {
    geometry_msgs::TransformStamped t;
    try
    {
      t = tf_.lookupTransform(o_.frame_id, header.frame_id, header.stamp);
    }
    catch (const tf2::TransformException&)
    {
      ++stats.no_tf;
      return;
    }
    to_world(poseOf(t.transform));
    const auto& o = t.transform.translation;
    const auto t0 = std::chrono::steady_clock::now();
    integrator_.integrate(points_, octomap::point3d(o.x, o.y, o.z), tree_);
    stats.integrate_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++stats.integrated;
  }

  const BagSourceOptions& o_;
  tf2::BufferCore& tf_;
  FastIntegrator& integrator_;
  octomap::OcTree& tree_;
  sensor_msgs::CameraInfo::ConstPtr info_;
  octomap::Pointcloud points_;
};
}  // namespace

BagStats integrateBag(const BagSourceOptions& options, FastIntegrator& integrator, octomap::OcTree& tree,
                      const ProgressCallback& progress)
{
  // Without a node, ros::Time (read by rosbag and tf2's buffer) must be set to wall time by hand.
  ros::Time::init();
  try
  {
    rosbag::Bag bag(options.bag_path, rosbag::bagmode::Read);
    const std::unique_ptr<tf2::BufferCore> tf = loadTf(bag);
    const std::vector<std::string> topics = options.cloud_topic.empty() ?
                                                std::vector<std::string>{ options.depth_topic, options.info_topic } :
                                                std::vector<std::string>{ options.cloud_topic };
    rosbag::View view(bag, rosbag::TopicQuery(topics));
    BagIntegrator worker(options, *tf, integrator, tree);
    std::size_t done = 0;
    for (const rosbag::MessageInstance& m : view)
    {
      worker.handle(m);
      if (progress)
        progress(++done, view.size());
    }
    return worker.stats;
  }
  catch (const rosbag::BagException& e)
  {
    throw std::runtime_error("cannot read bag '" + options.bag_path + "': " + e.what());
  }
}

}  // namespace builder
}  // namespace spatial_change_detection
