#include "changes_feed.h"

#include <ros/names.h>

namespace spatial_change_detection
{
namespace
{
// More changes messages than this unpaired (no map compared for long): the oldest go.
constexpr std::size_t kMaxKept = 1000;
// How long a map waits for its changes message before it is compared in full [s].
constexpr double kPairingWaitS = 0.5;
}  // namespace

std::string changesTopic(const std::string& param, const std::string& target_topic)
{
  if (!param.empty())
    return param;
  return ros::names::append(ros::names::parentNamespace(target_topic), "octomap_changes");
}

ChangesFeed::ChangesFeed(ros::NodeHandle nh, const std::string& topic)
{
  sub_ = nh.subscribe(topic, 50, &ChangesFeed::callback, this);
}

void ChangesFeed::callback(const scd_msgs::OctomapChanges::ConstPtr& msg)
{
  if (!messages_.empty() && msg->sequence <= messages_.rbegin()->first)
  {
    // The sequence went back: the builder restarted, so nothing before is a base any more.
    ROS_INFO("%s: sequence restarted (%lu after %lu): next map compared in full", sub_.getTopic().c_str(),
             static_cast<unsigned long>(msg->sequence), static_cast<unsigned long>(messages_.rbegin()->first));
    messages_.clear();
    base_ = 0;
  }
  messages_[msg->sequence] = msg;
  while (messages_.size() > kMaxKept)
    messages_.erase(messages_.begin());
}

std::uint64_t ChangesFeed::sequenceOf(const std_msgs::Header& map) const
{
  std::uint64_t found = 0;
  for (const auto& entry : messages_)
  {
    if (entry.second->header.stamp != map.stamp)
      continue;
    if (found != 0)
      return 0;  // two publications of one stamp (a reset): which one this map is, is unknown
    found = entry.first;
  }
  return found;
}

bool ChangesFeed::boxesSince(const std_msgs::Header& map, std::vector<BoundingBox>* boxes) const
{
  boxes->clear();
  const std::uint64_t last = sequenceOf(map);
  if (base_ == 0 || last == 0 || last < base_)
    return false;
  for (std::uint64_t seq = base_ + 1; seq <= last; ++seq)
  {
    const auto it = messages_.find(seq);
    if (it == messages_.end() || it->second->full || it->second->header.frame_id != map.frame_id)
      return false;
    for (const scd_msgs::AxisAlignedBox& b : it->second->boxes)
      boxes->push_back(BoundingBox::fromMinMax({ { b.min.x, b.min.y, b.min.z } }, { { b.max.x, b.max.y, b.max.z } }));
  }
  return true;
}

void ChangesFeed::compared(const std_msgs::Header& map)
{
  base_ = sequenceOf(map);
  if (base_ != 0)
    messages_.erase(messages_.begin(), messages_.lower_bound(base_));  // the base itself stays for its stamp
}

bool ChangesFeed::pending(const std_msgs::Header& map, const ros::WallTime& map_arrival) const
{
  return sequenceOf(map) == 0 && sub_.getNumPublishers() > 0 &&
         (ros::WallTime::now() - map_arrival).toSec() < kPairingWaitS;
}

}  // namespace spatial_change_detection
