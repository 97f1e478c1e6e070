// detector_node: the core detector on live Octomap topics (thin ROS adapter, see README).
#ifndef SPATIAL_CHANGE_DETECTION_NODE_DETECTOR_NODE_H
#define SPATIAL_CHANGE_DETECTION_NODE_DETECTOR_NODE_H

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <boost/thread/recursive_mutex.hpp>
#include <dynamic_reconfigure/server.h>
#include <octomap/OcTree.h>
#include <octomap_compat_msgs/Octomap.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include "spatial_change_detection/DetectorConfig.h"
#include "scd_core/cell_export.h"
#include "scd_core/detection.h"
#include "scd_core/incremental_detection.h"
#include "scd_core/regions_io.h"
#include "changes_feed.h"
#include "delta_feed.h"
#include "camera_views.h"
#include "cycle_pacer.h"
#include "ros_params.h"

namespace spatial_change_detection
{
class DetectorNode
{
public:
  /// Reads params, advertises outputs, subscribes; throws std::invalid_argument on a bad NodeConfig.
  DetectorNode(ros::NodeHandle nh, ros::NodeHandle pnh);

private:
  struct TreeInput
  {
    std::unique_ptr<octomap::OcTree> tree;
    std_msgs::Header header;
  };

  void modelCallback(const octomap_compat_msgs::Octomap::ConstPtr& msg);
  void targetCallback(const octomap_compat_msgs::Octomap::ConstPtr& msg);
  bool decode(const octomap_compat_msgs::Octomap& msg, const std::string& what, TreeInput* input);
  /// Decodes the map that arrived last, if any; false if it was refused.
  bool decodeLatestTarget();
  /// ~target_deltas: a full map where one is needed, then the deltas since; false to wait a tick
  /// for the delta that pairs a full map with its sequence.
  bool advanceTarget();
  /// Subscribed to the full target map only while the deltas cannot keep the copy (start, gaps,
  /// a target without deltas): the builder serialises maps only for subscribers.
  void subscribeTarget(bool wanted);
  void reconfigure(DetectorConfig& dynamic, uint32_t level);
  bool reloadService(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  void checkRegions(const ros::WallTimerEvent& event);
  void checkSilence(const ros::WallTimerEvent& event);
  bool reloadRegions(std::string* message);
  void tick(const ros::WallTimerEvent& event);
  bool inputsUsable();
  void runCycle();
  /// Octree mode: incremental when the changes feed pairs this map with the last, else in full.
  DetectionResult compareOctrees();
  /// ~target_deltas with ~incremental: near the boxes of the deltas applied since the last cycle.
  DetectionResult compareDeltaTarget();
  void publishCells();
  void cellsSubscribed(const ros::SingleSubscriberPublisher& subscriber);
  std::string regionsFrame(const std::string& target_frame) const;
  void applySearchableFile();

  ros::NodeHandle nh_, pnh_;
  NodeConfig node_config_;
  DetectionConfig config_;
  // Its own mutex: applySearchableFile() calls updateConfig(), which locks it (dynamic_reconfigure
  // warns that a server owning the mutex it locks there can deadlock).
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<DetectorConfig>> reconfigure_server_;
  ros::Subscriber model_sub_, target_sub_;
  ros::Publisher inconsistencies_pub_, markers_pub_, cycle_time_pub_, cells_pub_, compare_mode_pub_, input_time_pub_;
  ros::ServiceServer reload_srv_;
  ros::WallTimer tick_timer_, regions_timer_, silence_timer_;
  bool model_heard_ = false, target_heard_ = false;  ///< a message arrived (even a refused one)
  TreeInput model_, target_;
  octomap_compat_msgs::Octomap::ConstPtr latest_target_;  ///< arrived, not decoded yet
  std::unique_ptr<ChangesFeed> changes_;  ///< octree mode with ~incremental, without ~target_deltas
  std::unique_ptr<DeltaFeed> deltas_;     ///< octree mode with ~target_deltas
  std::string target_topic_;              ///< resolved, also while unsubscribed
  std::uint64_t target_sequence_ = 0;     ///< publication the target copy is (0: not known)
  bool need_full_ = true;                 ///< the deltas cannot advance the copy: a full map is needed
  std::vector<BoundingBox> delta_boxes_;  ///< changed boxes [m] of the deltas since the last cycle
  bool delta_boxes_valid_ = false;        ///< false: the copy was replaced since, compare in full
  double input_s_ = 0.0;  ///< [s] wall time decoding target maps / applying deltas since the last cycle
  IncrementalDetector incremental_;
  ros::WallTime target_arrival_;
  CyclePacer pacer_;  ///< at most max_rate_hz cycles per second on average
  RegionSet regions_;
  std::unique_ptr<CameraViewTracker> camera_views_;  ///< set when ~camera_frame names one
  std::string regions_xml_;        ///< last seen regions params, to notice changes
  std::string searchable_frame_;   ///< frame of a searchable box loaded from file ("" = target frame)
  bool dirty_ = false;             ///< inputs or settings changed since the last cycle
  // The last cycle's result; its cells cloud is only built while someone listens (cells_unsent_
  // until then).
  DetectionResult last_result_;
  double last_resolution_m_ = 0.0;
  std_msgs::Header cells_header_;
  bool cells_unsent_ = false;
};

}  // namespace spatial_change_detection

#endif
