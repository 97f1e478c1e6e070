#include "delta_feed.h"

#include <algorithm>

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

namespace
{
BoundingBox unite(const BoundingBox& a, const BoundingBox& b)
{
  const Vec3 lo_a = a.min(), hi_a = a.max(), lo_b = b.min(), hi_b = b.max();
  Vec3 lo, hi;
  for (int i = 0; i < 3; ++i)
  {
    lo[i] = std::min(lo_a[i], lo_b[i]);
    hi[i] = std::max(hi_a[i], hi_b[i]);
  }
  return BoundingBox::fromMinMax(lo, hi);
}
}  // namespace

void addChangedBox(const BoundingBox& box, std::vector<BoundingBox>* boxes)
{
  BoundingBox merged = box;
  for (bool again = true; again;)
  {
    again = false;
    for (auto it = boxes->begin(); it != boxes->end(); ++it)
    {
      const BoundingBox u = unite(merged, *it);
      if (u.volume() <= merged.volume() + it->volume())
      {
        merged = u;
        boxes->erase(it);
        again = true;  // the bigger box may now take others
        break;
      }
    }
  }
  boxes->push_back(merged);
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
        addChangedBox(BoundingBox::fromMinMax({ { b.min.x, b.min.y, b.min.z } }, { { b.max.x, b.max.y, b.max.z } }),
                      boxes);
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
