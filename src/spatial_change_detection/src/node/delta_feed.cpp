#include "delta_feed.h"

#include <ros/names.h>

#include "scd_core/octree_delta.h"
#include "spatial_change_detection/delta_conversions.h"

namespace spatial_change_detection
{
namespace
{
// Deltas kept while no map can take them (waiting for a full map): the oldest go beyond this.
constexpr std::size_t kMaxKept = 200;
// How long a full map waits for its delta before it is used without one [s] (as ChangesFeed).
constexpr double kPairingWaitS = 0.5;
constexpr double kThrottleS = 5.0;
}  // namespace

std::string deltaTopic(const std::string& param, const std::string& target_topic)
{
  if (!param.empty())
    return param;
  return ros::names::append(ros::names::parentNamespace(target_topic), "octomap_delta");
}

DeltaFeed::DeltaFeed(ros::NodeHandle nh, const std::string& topic)
{
  sub_ = nh.subscribe(topic, 50, &DeltaFeed::callback, this);
}

void DeltaFeed::callback(const scd_msgs::OctomapDelta::ConstPtr& msg)
{
  heard_ = true;
  const std::uint64_t seq = msg->changes.sequence;
  if (!messages_.empty() && seq <= messages_.rbegin()->first)
  {
    ROS_INFO("%s: sequence restarted (%lu after %lu): a full map is needed", sub_.getTopic().c_str(),
             static_cast<unsigned long>(seq), static_cast<unsigned long>(messages_.rbegin()->first));
    messages_.clear();
  }
  messages_[seq] = msg;
  while (messages_.size() > kMaxKept)
    messages_.erase(messages_.begin());
}

std::uint64_t DeltaFeed::sequenceOf(const std_msgs::Header& map) const
{
  std::uint64_t found = 0;
  for (const auto& entry : messages_)
  {
    if (entry.second->changes.header.stamp != map.stamp)
      continue;
    if (found != 0)
      return 0;  // two publications of one stamp (a reset): which one this map is, is unknown
    found = entry.first;
  }
  return found;
}

bool DeltaFeed::pending(const std_msgs::Header& map, const ros::WallTime& map_arrival) const
{
  return sequenceOf(map) == 0 && sub_.getNumPublishers() > 0 &&
         (ros::WallTime::now() - map_arrival).toSec() < kPairingWaitS;
}

bool DeltaFeed::advance(octomap::OcTree* tree, std::uint64_t* sequence, std_msgs::Header* header,
                        std::vector<BoundingBox>* boxes)
{
  messages_.erase(messages_.begin(), messages_.upper_bound(*sequence));  // applied, or older than the map
  while (!messages_.empty())
  {
    const scd_msgs::OctomapDelta& d = *messages_.begin()->second;
    const scd_msgs::OctomapChanges& c = d.changes;
    std::string error;
    OctreeDelta delta;
    if (c.sequence != *sequence + 1 || c.full)
      error = c.full ? "a full publication" : "a gap in the sequence";
    else if (c.header.frame_id != header->frame_id || c.resolution != tree->getResolution())
      error = "frame '" + c.header.frame_id + "' / resolution " + std::to_string(c.resolution) + " changed";
    else if (msgToDelta(d, &delta, &error) && applyDelta(delta, tree, &error))
    {
      for (const scd_msgs::AxisAlignedBox& b : c.boxes)
        boxes->push_back(BoundingBox::fromMinMax({ { b.min.x, b.min.y, b.min.z } }, { { b.max.x, b.max.y, b.max.z } }));
      *sequence = c.sequence;
      *header = c.header;
      messages_.erase(messages_.begin());
      continue;
    }
    need_from_ = c.sequence;
    ROS_WARN_THROTTLE(kThrottleS, "%s: delta %lu not applied to the map of %lu (%s): waiting for a full map",
                      sub_.getTopic().c_str(), static_cast<unsigned long>(c.sequence),
                      static_cast<unsigned long>(*sequence), error.c_str());
    return false;
  }
  return true;
}

}  // namespace spatial_change_detection
