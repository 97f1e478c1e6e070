#include "detector_node.h"

#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include <std_msgs/Float64.h>
#include <std_msgs/String.h>

#include "cells_cloud.h"
#include "outputs.h"
#include "spatial_change_detection/octomap_conversions.h"

namespace spatial_change_detection
{
namespace
{
constexpr double kThrottleS = 5.0;  // bad input repeats at sensor rate: log it every few seconds
// The timer looks for new input this many times per 1/max_rate_hz: a map that arrives just after
// a look waits a quarter period for its cycle, not a whole one (live latency, bench/results/live.md).
constexpr double kTicksPerCycle = 4.0;
const char* const kNeverRead = "<regions not read yet>";
}

DetectorNode::DetectorNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh)
{
  node_config_ = readNodeConfig(pnh_);
  const std::string error = node_config_.validate();
  if (!error.empty())
    throw std::invalid_argument(error);
  inconsistencies_pub_ = pnh_.advertise<scd_msgs::InconsistencyArray>("inconsistencies", 1, true);
  markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  cycle_time_pub_ = pnh_.advertise<std_msgs::Float64>("cycle_time_s", 1);
  input_time_pub_ = pnh_.advertise<std_msgs::Float64>("input_time_s", 1);
  compare_mode_pub_ = pnh_.advertise<std_msgs::String>("compare_mode", 1);
  cells_pub_ = pnh_.advertise<sensor_msgs::PointCloud2>(
      "inconsistent_cells", 1, [this](const ros::SingleSubscriberPublisher& s) { cellsSubscribed(s); },
      ros::SubscriberStatusCallback(), ros::VoidConstPtr(), true);
  reconfigure_server_ = std::make_unique<dynamic_reconfigure::Server<DetectorConfig>>(reconfigure_mutex_, pnh_);
  applySearchableFile();
  reconfigure_server_->setCallback([this](DetectorConfig& c, uint32_t level) { reconfigure(c, level); });
  target_sub_ = nh_.subscribe("target_octomap", 1, &DetectorNode::targetCallback, this);
  target_topic_ = target_sub_.getTopic();
  if (!node_config_.camera_frame.empty())
  {
    camera_views_ = std::make_unique<CameraViewTracker>(nh_, node_config_.fixed_frame, node_config_.camera_frame);
    const HeadOnConfig& h = node_config_.head_on;
    ROS_INFO("missing clusters need head-on views of camera_frame '%s': fov %.1f x %.1f deg, range %.2f m, "
             "incidence < %.1f deg",
             node_config_.camera_frame.c_str(), h.hfov_deg, h.vfov_deg, h.max_range_m, h.max_incidence_deg);
  }
  if (node_config_.mode == "octree")
  {
    model_sub_ = nh_.subscribe("model_octomap", 1, &DetectorNode::modelCallback, this);
    if (node_config_.target_deltas)
      deltas_ = std::make_unique<DeltaFeed>(nh_, deltaTopic(node_config_.delta_topic, target_topic_));
    else if (node_config_.incremental)
      changes_ = std::make_unique<ChangesFeed>(nh_, changesTopic(node_config_.changes_topic, target_topic_));
  }
  else
  {
    reload_srv_ = pnh_.advertiseService("reload_regions", &DetectorNode::reloadService, this);
    regions_timer_ = nh_.createWallTimer(ros::WallDuration(node_config_.regions_check_period_s),
                                         &DetectorNode::checkRegions, this);
    std::string message;
    regions_xml_ = kNeverRead;
    reloadRegions(&message);
    if (config_.missing_ratio <= 0.0)
      ROS_WARN("regions mode with missing_ratio 0: occupied regions are reported missing only when "
               "occupied/known < missing_ratio, so never; set e.g. 0.2");
  }
  tick_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / (kTicksPerCycle * node_config_.max_rate_hz)),
                                    &DetectorNode::tick, this);
  silence_timer_ = nh_.createWallTimer(ros::WallDuration(node_config_.input_timeout_s), &DetectorNode::checkSilence,
                                       this);
  ROS_INFO("exceeding clusters need %.0f %% of their volume firmly free in the model (p <= %.2f)",
           100.0 * node_config_.exceeding_firm_free_min_fraction, node_config_.model_firm_free_max_probability);
  ROS_INFO("clusters continue up to %.3f m over surface the other map has no evidence for",
           node_config_.unseen_growth_m);
  ROS_INFO("detector_node: mode %s, fixed_frame '%s', max_rate_hz %.2f, regions_namespace %s, algorithm %s, "
           "exceeding_ratio %.3f, "
           "missing_ratio %.3f, volume_threshold_m3 %.6f, min_extent_m %.3f, min_width_m %.3f, min_cells %d, tolerance_m %.3f, "
           "free_max_probability %.3f, "
           "occupied_min_probability %.3f, searchable %s",
           node_config_.mode.c_str(), node_config_.fixed_frame.c_str(), node_config_.max_rate_hz,
           node_config_.regions_namespace.c_str(),
           toString(config_.algorithm).c_str(), config_.exceeding_ratio, config_.missing_ratio,
           config_.volume_threshold_m3, config_.min_extent_m, config_.min_width_m, config_.min_cells, config_.tolerance_m,
           config_.free_max_probability,
           config_.occupied_min_probability, config_.searchable ? "on" : "off");
}

void DetectorNode::applySearchableFile()
{
  if (node_config_.searchable_file.empty())
    return;
  SearchableBox box;
  std::string error;
  if (!loadSearchableFile(node_config_.searchable_file, &box, &error))
  {
    ROS_ERROR("~searchable_file: %s (comparing without it)", error.c_str());
    return;
  }
  // updateConfig() replaces every value, not only the box's: start from everything the params
  // say (what the server itself loaded), not from the .cfg defaults.
  DetectorConfig dynamic = DetectorConfig::__getDefault__();
  dynamic.__fromServer__(pnh_);
  dynamic.__clamp__();
  setSearchable(box, &dynamic);
  searchable_frame_ = box.frame_id;
  reconfigure_server_->updateConfig(dynamic);
}

void DetectorNode::reconfigure(DetectorConfig& dynamic, uint32_t /*level*/)
{
  DetectionConfig candidate = toDetectionConfig(dynamic);
  candidate.viewpoints_m = node_config_.viewpoints_m;
  candidate.exceeding_firm_free_min_fraction = node_config_.exceeding_firm_free_min_fraction;
  candidate.model_firm_free_max_probability = node_config_.model_firm_free_max_probability;
  candidate.unseen_growth_m = node_config_.unseen_growth_m;
  const std::string error = candidate.validate();
  if (!error.empty())
  {
    ROS_ERROR("dynamic_reconfigure: %s; keeping the previous settings", error.c_str());
    return;
  }
  config_ = candidate;
  incremental_.reset();
  dirty_ = true;
}

bool DetectorNode::decode(const octomap_compat_msgs::Octomap& msg, const std::string& what, TreeInput* input)
{
  std::string error;
  std::unique_ptr<octomap::OcTree> tree = msgToOcTree(msg, &error);
  if (!tree)
  {
    ROS_ERROR_THROTTLE(kThrottleS, "%s octree refused: %s", what.c_str(), error.c_str());
    return false;
  }
  input->tree = std::move(tree);
  input->header = msg.header;
  dirty_ = true;
  return true;
}

void DetectorNode::modelCallback(const octomap_compat_msgs::Octomap::ConstPtr& msg)
{
  model_heard_ = true;
  incremental_.reset();  // before the old model goes: a new tree may get its address
  decode(*msg, "model", &model_);
}

void DetectorNode::targetCallback(const octomap_compat_msgs::Octomap::ConstPtr& msg)
{
  target_heard_ = true;
  target_arrival_ = ros::WallTime::now();
  // Decoded when a cycle runs: a live builder sends maps faster than cycles run, and decoding a
  // 2 cm aisle map costs about as much as comparing it; the maps a cycle skips cost nothing.
  latest_target_ = msg;
  dirty_ = true;
}

bool DetectorNode::decodeLatestTarget()
{
  if (!latest_target_)
    return true;
  const ros::WallTime start = ros::WallTime::now();
  const bool ok = decode(*latest_target_, "target", &target_);
  latest_target_.reset();
  input_s_ += (ros::WallTime::now() - start).toSec();
  return ok;
}

bool DetectorNode::advanceTarget()
{
  if (latest_target_ && (need_full_ || target_sequence_ == 0))
  {
    if (deltas_->pending(latest_target_->header, target_arrival_))
      return false;
    // 0: no delta pairs it (a target without deltas): used alone, as without ~target_deltas.
    const std::uint64_t sequence = deltas_->sequenceOf(latest_target_->header);
    if (sequence != 0 && sequence < deltas_->needFrom())
      latest_target_.reset();  // a latched map older than the deltas kept
    else if (decodeLatestTarget())
    {
      target_sequence_ = sequence;
      need_full_ = sequence == 0;
      delta_boxes_valid_ = false;
      delta_boxes_.clear();
      if (sequence != 0)
        ROS_INFO_THROTTLE(kThrottleS, "target map %lu decoded; deltas from %s keep it from now on",
                          static_cast<unsigned long>(sequence), deltas_->topic().c_str());
    }
  }
  if (target_.tree && target_sequence_ != 0 && !need_full_)
  {
    const std::uint64_t before = target_sequence_;
    const ros::WallTime start = ros::WallTime::now();
    need_full_ = !deltas_->advance(target_.tree.get(), &target_sequence_, &target_.header, &delta_boxes_);
    input_s_ += (ros::WallTime::now() - start).toSec();
    dirty_ = dirty_ || target_sequence_ != before;
  }
  subscribeTarget(need_full_ || target_sequence_ == 0);
  return true;
}

void DetectorNode::subscribeTarget(bool wanted)
{
  if (wanted && !target_sub_)
    target_sub_ = nh_.subscribe("target_octomap", 1, &DetectorNode::targetCallback, this);
  else if (!wanted && target_sub_)
  {
    target_sub_.shutdown();
    latest_target_.reset();
  }
}

bool DetectorNode::reloadService(std_srvs::Trigger::Request& /*request*/, std_srvs::Trigger::Response& response)
{
  regions_xml_ = kNeverRead;  // force a re-read even if the params look unchanged
  response.success = reloadRegions(&response.message);
  return true;
}

void DetectorNode::checkRegions(const ros::WallTimerEvent& /*event*/)
{
  std::string message;
  reloadRegions(&message);
}

void DetectorNode::checkSilence(const ros::WallTimerEvent& /*event*/)
{
  // A mistyped remap subscribes to a topic nobody publishes and ROS says nothing: say it here.
  std::vector<const ros::Subscriber*> waiting;
  if (!target_heard_ && !(deltas_ && deltas_->heard()))
    waiting.push_back(&target_sub_);
  if (model_sub_ && !model_heard_)
    waiting.push_back(&model_sub_);
  for (const ros::Subscriber* sub : waiting)
    ROS_WARN("no map received on %s yet (%u publishers; `rostopic info %s`), waiting", sub->getTopic().c_str(),
             sub->getNumPublishers(), sub->getTopic().c_str());
  if (waiting.empty())
    silence_timer_.stop();
}

bool DetectorNode::reloadRegions(std::string* message)
{
  XmlRpc::XmlRpcValue value;
  if (!nh_.getParam(node_config_.regions_namespace, value))
    value = XmlRpc::XmlRpcValue();
  const std::string xml = value.valid() ? value.toXml() : "";
  if (xml == regions_xml_)
    return !regions_.regions.empty();  // unchanged
  regions_xml_ = xml;
  std::vector<std::string> errors;
  const bool ok = value.valid() && regionsFromParams(value, &regions_, &errors);
  if (!ok)
    regions_.regions.clear();
  for (const std::string& error : errors)
    ROS_WARN("regions at %s: %s", node_config_.regions_namespace.c_str(), error.c_str());
  if (!value.valid())
    ROS_WARN("no regions at %s (rosparam load regions.yaml %s)",
                      node_config_.regions_namespace.c_str(), node_config_.regions_namespace.c_str());
  *message = std::to_string(regions_.regions.size()) + " regions loaded, " + std::to_string(errors.size()) + " refused";
  ROS_INFO("regions at %s: %s", node_config_.regions_namespace.c_str(), message->c_str());
  dirty_ = true;
  return ok && errors.empty();
}

void DetectorNode::tick(const ros::WallTimerEvent& /*event*/)
{
  if (!pacer_.mayStart(ros::WallTime::now().toSec(), node_config_.max_rate_hz))
    return;
  if (deltas_)
  {
    if (!advanceTarget())
      return;
  }
  else if (dirty_ && !decodeLatestTarget())
  {
    dirty_ = false;  // a refused map: the tree compared last is unchanged
    return;
  }
  if (!dirty_ || !inputsUsable())
    return;
  if (changes_ && changes_->pending(target_.header, target_arrival_))
    return;  // its changes message is on its way: one tick more saves a full comparison
  dirty_ = false;
  pacer_.start(ros::WallTime::now().toSec(), node_config_.max_rate_hz);
  runCycle();
}

bool DetectorNode::inputsUsable()
{
  const bool regions_mode = node_config_.mode == "regions";
  if (!target_.tree || (!regions_mode && !model_.tree))
    return false;  // waiting for data
  const std::string& frame = target_.header.frame_id;
  std::string problem;
  if (target_.tree->size() == 0)
    problem = "target octree is empty";
  else if (!node_config_.fixed_frame.empty() && frame != node_config_.fixed_frame)
    problem = "target octree in '" + frame + "', ~fixed_frame is '" + node_config_.fixed_frame + "'";
  else if (!regions_mode && model_.tree->size() == 0)
    problem = "model octree is empty";
  else if (!regions_mode && model_.header.frame_id != frame)
    problem = "frame mismatch: model in '" + model_.header.frame_id + "', target in '" + frame + "'";
  else if (regions_mode && regionsFrame(frame) != frame)
    problem = "frame mismatch: regions in '" + regionsFrame(frame) + "', target in '" + frame + "'";
  else if (config_.searchable && !searchable_frame_.empty() && searchable_frame_ != frame)
    problem = "frame mismatch: searchable box in '" + searchable_frame_ + "', target in '" + frame + "'";
  if (problem.empty())
    return true;
  ROS_WARN_THROTTLE(kThrottleS, "detection skipped: %s", problem.c_str());
  dirty_ = false;  // the same inputs would fail again; wait for new ones
  return false;
}

void DetectorNode::runCycle()
{
  const bool regions_mode = node_config_.mode == "regions";
  DetectionResult result = regions_mode ? detectRegionChanges(regions_.regions, *target_.tree, config_) :
                                          compareOctrees();
  if (!result.ok())
  {
    ROS_ERROR_THROTTLE(kThrottleS, "detection failed: %s", result.error.c_str());
    return;
  }
  if (camera_views_ && !regions_mode)
  {
    const std::size_t dropped =
        dropGrazedMissing(&result.clusters, *model_.tree, *target_.tree, camera_views_->views(), node_config_.head_on,
                          EvidenceRule::fromProbabilities(config_.free_max_probability, config_.occupied_min_probability),
                          config_.min_cells);
    ROS_DEBUG("%zu missing clusters only grazed by %zu camera views", dropped, camera_views_->views().size());
  }
  CycleInfo info;
  info.header = target_.header;
  info.regions_mode = regions_mode;
  info.model_id = regions_mode ? node_config_.regions_namespace : model_sub_.getTopic();
  info.target_id = target_topic_;
  info.resolution_m = target_.tree->getResolution();
  info.config = config_;
  inconsistencies_pub_.publish(toMsg(result, info));
  markers_pub_.publish(makeMarkers(result, info, regions_mode ? regions_.regions : std::vector<Region>{}));
  std_msgs::Float64 cycle;
  cycle.data = result.timing.total_s;
  cycle_time_pub_.publish(cycle);
  std_msgs::Float64 input;
  input.data = input_s_;
  input_time_pub_.publish(input);
  input_s_ = 0.0;
  ROS_DEBUG("detection: %zu clusters in %.4f s", result.clusters.size(), result.timing.total_s);
  last_result_ = std::move(result);
  last_resolution_m_ = info.resolution_m;
  cells_header_ = info.header;
  cells_unsent_ = true;
  if (cells_pub_.getNumSubscribers() > 0)
    publishCells();
}

DetectionResult DetectorNode::compareOctrees()
{
  if (deltas_ && node_config_.incremental)
    return compareDeltaTarget();
  if (!changes_)
    return detectOctreeChanges(*model_.tree, *target_.tree, config_);
  std::vector<BoundingBox> boxes;
  bool incremental = false;
  DetectionResult result = changes_->boxesSince(target_.header, &boxes) ?
                               incremental_.update(*model_.tree, *target_.tree, config_, boxes, &incremental) :
                               incremental_.compareAll(*model_.tree, *target_.tree, config_);
  changes_->compared(target_.header);
  if (!result.ok())
    incremental_.reset();
  std_msgs::String mode;
  mode.data = incremental ? "incremental" : "full";
  compare_mode_pub_.publish(mode);
  ROS_DEBUG("%s comparison over %zu changed boxes", mode.data.c_str(), boxes.size());
  return result;
}

DetectionResult DetectorNode::compareDeltaTarget()
{
  bool incremental = false;
  DetectionResult result = delta_boxes_valid_ ?
                               incremental_.update(*model_.tree, *target_.tree, config_, delta_boxes_, &incremental) :
                               incremental_.compareAll(*model_.tree, *target_.tree, config_);
  ROS_DEBUG("%s comparison over %zu changed boxes", incremental ? "incremental" : "full", delta_boxes_.size());
  delta_boxes_.clear();
  delta_boxes_valid_ = result.ok();
  if (!result.ok())
    incremental_.reset();
  std_msgs::String mode;
  mode.data = incremental ? "incremental" : "full";
  compare_mode_pub_.publish(mode);
  return result;
}

std::string DetectorNode::regionsFrame(const std::string& target_frame) const
{
  if (!regions_.frame_id.empty())
    return regions_.frame_id;
  return node_config_.fixed_frame.empty() ? target_frame : node_config_.fixed_frame;
}

void DetectorNode::publishCells()
{
  cells_pub_.publish(toCloud(inconsistentCellPoints(last_result_, last_resolution_m_), cells_header_));
  cells_unsent_ = false;
}

void DetectorNode::cellsSubscribed(const ros::SingleSubscriberPublisher& /*subscriber*/)
{
  // Cycles without listeners skipped the cloud: the latched one is stale, so send the current one.
  if (cells_unsent_)
    publishCells();
}

}  // namespace spatial_change_detection
