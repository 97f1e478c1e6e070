// The builder's octomap_delta stream: the detector's own copy of the target map, advanced one
// publication at a time, so that a cycle needs no full map (only to start and after a gap).
#ifndef SPATIAL_CHANGE_DETECTION_NODE_DELTA_FEED_H
#define SPATIAL_CHANGE_DETECTION_NODE_DELTA_FEED_H

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <octomap/OcTree.h>
#include <ros/ros.h>
#include <scd_msgs/OctomapDelta.h>
#include <std_msgs/Header.h>

#include "scd_core/bounding_box.h"

namespace spatial_change_detection
{
/// ~delta_topic's default: octomap_delta beside the target topic, as changesTopic().
std::string deltaTopic(const std::string& param, const std::string& target_topic);

/**
 * Adds `box` to `boxes` [m], merged with each box whose union with it costs no more volume than
 * the two apart: the incremental comparison's cost is the sum of its boxes' volumes, and the boxes
 * of successive views overlap most of the way (unmerged, a cycle that falls behind compares the
 * same space once per delta and falls further behind).
 */
void addChangedBox(const BoundingBox& box, std::vector<BoundingBox>* boxes);

class DeltaFeed
{
public:
  DeltaFeed(ros::NodeHandle nh, const std::string& topic);

  /// The sequence of the one delta stamped as `map` (a full map's publication), 0 if none or several.
  std::uint64_t sequenceOf(const std_msgs::Header& map) const;
  /// True while the delta of `map`, which arrived at map_arrival, may still come (separate connections).
  bool pending(const std_msgs::Header& map, const ros::WallTime& map_arrival) const;

  /**
   * Applies the deltas after *sequence that have arrived, in order, to `tree` (the map of
   * publication *sequence), advancing *sequence and *header; their boxes [m] are appended to
   * *boxes. @return false if the next one cannot be applied (a gap in the sequence, a `full` one,
   * another frame or resolution, or a malformed one, logged): the caller needs a full map whose
   * sequence is at least needFrom(); the tree stays the map of *sequence.
   */
  bool advance(octomap::OcTree* tree, std::uint64_t* sequence, std_msgs::Header* header,
               std::vector<BoundingBox>* boxes);
  /// After advance() failed: the lowest sequence of a full map the later deltas build on.
  std::uint64_t needFrom() const { return need_from_; }
  bool heard() const { return heard_; }
  std::string topic() const { return sub_.getTopic(); }

private:
  void callback(const scd_msgs::OctomapDelta::ConstPtr& msg);

  ros::Subscriber sub_;
  std::map<std::uint64_t, scd_msgs::OctomapDelta::ConstPtr> messages_;  ///< by sequence
  std::uint64_t need_from_ = 0;
  bool heard_ = false;
};

}  // namespace spatial_change_detection

#endif
