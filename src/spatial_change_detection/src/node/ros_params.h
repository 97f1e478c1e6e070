/**
 * @file ros_params.h
 * @brief The one place where detector_node's rosparams and dynamic_reconfigure values become
 *        core Configs, and where regions are read from the parameter server.
 */
#ifndef SPATIAL_CHANGE_DETECTION_ROS_PARAMS_H
#define SPATIAL_CHANGE_DETECTION_ROS_PARAMS_H

#include <string>
#include <vector>

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include "spatial_change_detection/DetectorConfig.h"
#include "scd_core/detection_config.h"
#include "scd_core/incidence.h"
#include "scd_core/regions_io.h"

namespace spatial_change_detection
{
/// detector_node's parameters that do not change at runtime (private namespace).
struct NodeConfig
{
  std::string mode = "octree";                ///< ~mode: "octree" (mode 1) or "regions" (mode 2)
  double max_rate_hz = 2.0;                   ///< ~max_rate_hz: detection cycles per second at most, > 0
  std::string regions_namespace = "/regions";  ///< ~regions_namespace: where the regions params live
  double regions_check_period_s = 1.0;        ///< ~regions_check_period_s: param re-read period [s], > 0
  /// ~input_timeout_s: warn every this long [s], naming the topic, while an input has sent no map yet; > 0
  double input_timeout_s = 5.0;
  std::string searchable_file;                ///< ~searchable_file: searchable YAML loaded at start ("" = none)
  /// ~fixed_frame: REP 105 fixed frame the octrees must arrive in ("map" on a mobile robot, "world"
  /// for a fixed arm); regions and searchable files without frame_id are taken in it. "" = any.
  std::string fixed_frame = "world";
  /// ~viewpoints_m: [[x, y, z], ...] where the sensor stood, in the fixed frame [m] (a static
  /// camera: its position); DetectionConfig::viewpoints_m. [] = no visibility test.
  std::vector<Vec3> viewpoints_m;
  /// ~incremental: octree mode re-compares only where the builder's octomap_changes say the
  /// target changed (same result as a full comparison); false = every cycle in full.
  bool incremental = true;
  /// ~changes_topic: scd_msgs/OctomapChanges; "" = octomap_changes beside the target topic.
  std::string changes_topic;
  /// ~target_deltas: octree mode keeps its own copy of the target map from the builder's
  /// octomap_delta (same result as decoding each full map), subscribing to the target map only
  /// to start and after a gap; false = decode every map compared.
  bool target_deltas = true;
  /// ~delta_topic: scd_msgs/OctomapDelta; "" = octomap_delta beside the target topic.
  std::string delta_topic;
  /// ~camera_frame: the live camera's optical frame, looked up in fixed_frame by tf; a missing
  /// cluster is reported only if a camera pose looked at enough of it head-on. "" = no such test.
  std::string camera_frame;
  /// ~camera_hfov_deg, ~camera_vfov_deg, ~camera_max_range_m, ~head_on_max_incidence_deg.
  HeadOnConfig head_on;
  /// ~exceeding_firm_free_min_fraction: octree mode, an exceeding cluster is reported only if at
  /// least this fraction of its volume is firmly free in the model (DetectionConfig's field of that name);
  /// 0 = no such test. ~model_firm_free_max_probability: firmly free = probability <= this.
  double exceeding_firm_free_min_fraction = 0.5;
  double model_firm_free_max_probability = 0.2;
  /// ~unseen_growth_m: octree mode, how far a cluster continues over surface the other tree has
  /// no evidence for (DetectionConfig's field of that name) [m]; 0 = off.
  double unseen_growth_m = 0.0;
  std::string param_error;  ///< a param that could not be read (validate() reports it)

  /// @return empty if valid, else what is wrong.
  std::string validate() const;
};

/// Reads NodeConfig from the private node handle (defaults for missing params).
NodeConfig readNodeConfig(const ros::NodeHandle& pnh);

/// Core config from a dynamic_reconfigure config (same names as the rosparams).
DetectionConfig toDetectionConfig(const DetectorConfig& dynamic);

/// Copies a searchable box into the dynamic_reconfigure config (use_searchable_box = true).
void setSearchable(const SearchableBox& box, DetectorConfig* dynamic);

/**
 * Regions from a parameter tree as `rosparam load regions.yaml NS` leaves it:
 * {frame_id: world, regions: {id: {name, center, size, state}}} (frame_id "" if it names none).
 * Invalid regions are skipped with a message each in *errors.
 * @return false (and errors) if the tree has no `regions` struct.
 */
bool regionsFromParams(XmlRpc::XmlRpcValue& value, RegionSet* out, std::vector<std::string>* errors);

}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_ROS_PARAMS_H
