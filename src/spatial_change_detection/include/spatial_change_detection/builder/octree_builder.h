/**
 * @file octree_builder.h
 * @brief The ROS side of octree_builder_node: what octomap_server does for mapping, on scd_builder.
 *
 * Subscribes:  cloud_in (sensor_msgs/PointCloud2), through a tf2 message filter to ~frame_id
 * Publishes:   octomap_binary, octomap_full (octomap_compat_msgs/Octomap, latched, ~publish_rate_hz),
 *              occupied_cells_vis_array (visualization_msgs/MarkerArray, while subscribed),
 *              changed_cells (sensor_msgs/PointCloud2, after each cloud, while subscribed),
 *              octomap_changes (scd_msgs/OctomapChanges, latched, with each map: where it changed),
 *              octomap_delta (scd_msgs/OctomapDelta, latched, with each map while subscribed: the
 *              changes and the map's nodes there, to keep a copy of the map without full maps)
 * Services:    octomap_binary, octomap_full (octomap_compat_msgs/GetOctomap = octomap_msgs/GetOctomap),
 *              ~save (std_srvs/Trigger; writes rosparam ~save_path, .ot or .bt, only inside ~save_dir),
 *              ~reset (std_srvs/Empty; clears the map),
 *              ~clear_bbx (octomap_compat_msgs/BoundingBoxQuery; the box becomes unknown)
 * Reconfigure: ~sensor_model (cfg/OctreeBuilder.cfg: hit, miss, min, max, max_range)
 */
#ifndef SPATIAL_CHANGE_DETECTION_BUILDER_OCTREE_BUILDER_H
#define SPATIAL_CHANGE_DETECTION_BUILDER_OCTREE_BUILDER_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <dynamic_reconfigure/server.h>
#include <message_filters/subscriber.h>
#include <octomap/OcTree.h>
#include <octomap_compat_msgs/BoundingBoxQuery.h>
#include <octomap_compat_msgs/GetOctomap.h>
#include <scd_msgs/OctomapChanges.h>
#include <scd_msgs/OctomapDelta.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Empty.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>
#include <tf2_ros/transform_listener.h>

#include "spatial_change_detection/OctreeBuilderConfig.h"
#include "spatial_change_detection/builder/builder_diagnostics.h"
#include "scd_core/builder/builder_params.h"
#include "scd_core/builder/changed_bounds.h"
#include "scd_core/builder/fast_integrator.h"
#include "scd_core/builder/pose_jump_gate.h"
#include "scd_core/octree_delta.h"

namespace spatial_change_detection
{
namespace builder
{
class OctreeBuilder
{
public:
  /**
   * @param nh   topics (cloud_in, octomap_binary, octomap_full) are relative to it
   * @param pnh  private namespace: services and the ~save_path param
   */
  OctreeBuilder(ros::NodeHandle nh, ros::NodeHandle pnh, const BuilderNodeConfig& config);

  /** Writes the map to the configured save_path (for save_on_shutdown). @return success. */
  bool saveToConfiguredPath();

  std::size_t droppedClouds() const { return dropped_; }
  std::size_t refusedJumps() const { return jump_gate_.refused(); }

private:
  void onCloud(const sensor_msgs::PointCloud2ConstPtr& cloud);
  void onDropped(const sensor_msgs::PointCloud2ConstPtr& cloud, tf2_ros::filter_failure_reasons::FilterFailureReason why);
  void onPublishTimer(const ros::TimerEvent&);
  /** A bag loop under use_sim_time sends ROS time back: stale tf and queued clouds go. */
  void onClockCheck(const ros::WallTimerEvent&);
  /** Wall time: the status must keep coming while a bag is paused or time stands still. */
  void onDiagnosticsTimer(const ros::WallTimerEvent&);
  void publishMaps();
  /** What changed since the last publication (and, while subscribed, the delta), stamped as the
   *  map it goes with. */
  void publishChanges(const ros::Time& stamp);
  /** The next publication's octomap_changes (counts it). */
  scd_msgs::OctomapChanges changesMessage(const std::vector<KeyBounds>& boxes, bool all, const ros::Time& stamp);
  /** integrate() with the changed region tracked while a detector listens. */
  /** points_ (and, if not null, the same cloud as a depth frame for integration_scheme projective). */
  IntegrationStats integrateTracked(const octomap::point3d& origin, const DepthFrame* frame = nullptr);
  /** Fills msg with the map (binary or full); false on a serialisation error (logged). */
  bool mapMessage(bool binary, octomap_compat_msgs::Octomap* msg) const;
  /// Serialises and publishes one map only while someone listens (a 2 cm aisle map costs tens of
  /// ms per form and cloud); otherwise marks it stale for onMapSubscriber().
  void publishMap(const ros::Publisher& pub, bool binary, const ros::Time& stamp, bool* stale);
  /// A new subscriber to a map skipped since: the latched message is old, publish the current one.
  void onMapSubscriber(bool binary);
  /// publish_rate_hz <= 0: whether to publish after the cloud of `stamp` (not while clouds wait).
  bool caughtUp(const ros::Time& stamp) const;
  bool onSave(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onGetBinary(octomap_compat_msgs::GetOctomap::Request&, octomap_compat_msgs::GetOctomap::Response& res);
  bool onGetFull(octomap_compat_msgs::GetOctomap::Request&, octomap_compat_msgs::GetOctomap::Response& res);
  /** @throws std::invalid_argument on a bad box: roscpp hands its message to the caller. */
  bool onClearBox(octomap_compat_msgs::BoundingBoxQuery::Request& req, octomap_compat_msgs::BoundingBoxQuery::Response&);
  void onReconfigure(OctreeBuilderConfig& config, std::uint32_t level);

  BuilderNodeConfig config_;
  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  message_filters::Subscriber<sensor_msgs::PointCloud2> cloud_sub_;
  tf2_ros::MessageFilter<sensor_msgs::PointCloud2> tf_filter_;
  FastIntegrator integrator_;
  std::unique_ptr<octomap::OcTree> tree_;
  octomap::Pointcloud points_;      // reused between clouds
  std::vector<float> depth_;        // likewise: an organised cloud's depth image (projective scheme)
  std::vector<CellChange> changes_;  // likewise
  ros::Publisher binary_pub_, full_pub_, markers_pub_, changes_pub_, diagnostics_pub_, octomap_changes_pub_,
      delta_pub_;
  ros::ServiceServer save_srv_, reset_srv_, binary_srv_, full_srv_, clear_box_srv_;
  dynamic_reconfigure::Server<OctreeBuilderConfig> reconfigure_;
  ros::Timer publish_timer_;
  ros::WallTimer hold_timer_;  // publish_rate_hz <= 0: publishes a map caughtUp() held back
  ros::WallTimer clock_check_timer_;  // wall: a sim-time timer stalls when time goes back
  ros::WallTimer diagnostics_timer_;
  BuilderCounters last_reported_;
  ros::Time last_now_;
  std::string last_cloud_frame_;  // for the clock check's look at the newest tf
  std::string save_dir_;  // ~save is confined here (fixed at start)
  PoseJumpGate jump_gate_;
  ChangedBoundsTracker changed_bounds_;
  DeltaEncoder delta_encoder_;  // octomap_delta: only the cells that differ from what it sent
  std::uint64_t publications_ = 0;  // octomap_changes' sequence
  ros::Time last_stamp_;
  ros::Time last_publication_;  // clock time of the last publishMaps()
  static constexpr double kBehindS = 0.15;  // [s] a cloud older than this on arrival: others may wait
  static constexpr double kMaxHoldS = 0.5;  // [s] behind or not, publish at least this often
  std::size_t dropped_ = 0, integrated_ = 0;
  bool dirty_ = true;  // map changed since the last publication
  bool binary_stale_ = false, full_stale_ = false;  // a publication skipped for want of subscribers
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_BUILDER_OCTREE_BUILDER_H
