// The builder's octomap_changes stream, for the detector's incremental cycles: which boxes take
// the map compared last to the map at hand, or that it must be compared in full.
#ifndef SPATIAL_CHANGE_DETECTION_NODE_CHANGES_FEED_H
#define SPATIAL_CHANGE_DETECTION_NODE_CHANGES_FEED_H

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <scd_msgs/OctomapChanges.h>
#include <std_msgs/Header.h>

#include "scd_core/bounding_box.h"

namespace spatial_change_detection
{
/// ~changes_topic's default: octomap_changes beside the target topic (/robot_1/octomap_full ->
/// /robot_1/octomap_changes), where octree_builder publishes it; `param` if not empty.
std::string changesTopic(const std::string& param, const std::string& target_topic);

class ChangesFeed
{
public:
  ChangesFeed(ros::NodeHandle nh, const std::string& topic);

  /**
   * The boxes [m] holding every change between the map compared last (compared()) and `map`,
   * paired by header.stamp with the changes messages. false (compare in full) if there is no
   * earlier map, the map's changes message has not come, one is missing in between (a gap in
   * the sequence), one is `full`, or frames disagree.
   */
  bool boxesSince(const std_msgs::Header& map, std::vector<BoundingBox>* boxes) const;
  /// `map` was compared (in full or incrementally): the base of the next boxesSince().
  void compared(const std_msgs::Header& map);
  /// True while the changes message of `map`, which arrived at map_arrival, may still come: the
  /// two topics are separate connections, so their order is not guaranteed.
  bool pending(const std_msgs::Header& map, const ros::WallTime& map_arrival) const;
  std::string topic() const { return sub_.getTopic(); }

private:
  void callback(const scd_msgs::OctomapChanges::ConstPtr& msg);
  /// The sequence of the one changes message stamped as `map`, 0 if none or several.
  std::uint64_t sequenceOf(const std_msgs::Header& map) const;

  ros::Subscriber sub_;
  std::map<std::uint64_t, scd_msgs::OctomapChanges::ConstPtr> messages_;  ///< by sequence
  std::uint64_t base_ = 0;  ///< sequence of the map compared last, 0 = none
};

}  // namespace spatial_change_detection

#endif
