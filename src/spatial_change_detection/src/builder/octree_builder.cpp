#include "spatial_change_detection/builder/octree_builder.h"

#include <stdexcept>

#include <octomap_compat_msgs/Octomap.h>

#include "scd_core/builder/box_clear.h"
#include "scd_core/builder/organised_cloud.h"
#include "scd_core/builder/packed_cloud.h"
#include "scd_core/confined_path.h"
#include "spatial_change_detection/builder/changed_cells_cloud.h"
#include "spatial_change_detection/builder/cloud_conversion.h"
#include "spatial_change_detection/builder/occupancy_markers.h"
#include "scd_core/octree_delta.h"
#include "scd_core/octree_io.h"
#include "spatial_change_detection/delta_conversions.h"
#include "spatial_change_detection/octomap_conversions.h"

namespace spatial_change_detection
{
namespace builder
{
namespace
{
const char* reasonText(tf2_ros::filter_failure_reasons::FilterFailureReason why)
{
  switch (why)
  {
    case tf2_ros::filter_failure_reasons::OutTheBack:
      return "older than the tf buffer";
    case tf2_ros::filter_failure_reasons::EmptyFrameID:
      return "empty frame_id";
    default:
      return "no transform arrived in time (queue full)";
  }
}

// tf newer than now by more than this [s] is from before a jump back in time (a looping bag).
constexpr double kFutureTfS = 1.0;

SensorModelConfig toSensorModel(const OctreeBuilderConfig& c)
{
  return SensorModelConfig{ c.hit, c.miss, c.min, c.max, c.max_range };
}

void fromSensorModel(const SensorModelConfig& m, OctreeBuilderConfig* c)
{
  c->hit = m.prob_hit;
  c->miss = m.prob_miss;
  c->min = m.clamp_min;
  c->max = m.clamp_max;
  c->max_range = m.max_range_m;
}
}  // namespace

OctreeBuilder::OctreeBuilder(ros::NodeHandle nh, ros::NodeHandle pnh, const BuilderNodeConfig& config)
  : config_(config)
  , nh_(nh)
  , pnh_(pnh)
  , tf_listener_(tf_buffer_, nh)
  , cloud_sub_(nh, "cloud_in", 5)
  , tf_filter_(cloud_sub_, tf_buffer_, config.frame_id, config.tf_queue_size, nh)
  , integrator_(config.integrator)
  , tree_(integrator_.makeTree())
  , reconfigure_(ros::NodeHandle(pnh, "sensor_model"))  // names = the ~sensor_model/* rosparams
  , save_dir_(defaultConfinementDir(config.save_dir, config.save_path))
  , jump_gate_(config.max_pose_jump_m)
{
  tf_filter_.registerCallback(&OctreeBuilder::onCloud, this);
  tf_filter_.registerFailureCallback(
      [this](const sensor_msgs::PointCloud2ConstPtr& c, tf2_ros::filter_failure_reasons::FilterFailureReason why) {
        onDropped(c, why);
      });
  binary_pub_ = nh_.advertise<octomap_compat_msgs::Octomap>(
      "octomap_binary", 1, [this](const ros::SingleSubscriberPublisher&) { onMapSubscriber(true); },
      ros::SubscriberStatusCallback(), ros::VoidConstPtr(), true);
  full_pub_ = nh_.advertise<octomap_compat_msgs::Octomap>(
      "octomap_full", 1, [this](const ros::SingleSubscriberPublisher&) { onMapSubscriber(false); },
      ros::SubscriberStatusCallback(), ros::VoidConstPtr(), true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("occupied_cells_vis_array", 1, true);
  changes_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("changed_cells", 5);
  // Latched: a detector that joins late pairs the latched map with its changes message.
  octomap_changes_pub_ = nh_.advertise<scd_msgs::OctomapChanges>("octomap_changes", 10, true);
  // Latched likewise; a detector that falls behind by more than the queue sees a gap and takes a
  // full map.
  delta_pub_ = nh_.advertise<scd_msgs::OctomapDelta>("octomap_delta", 20, true);
  // The global /diagnostics topic, as every ROS driver reports its health.
  diagnostics_pub_ = nh_.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 5);
  save_srv_ = pnh_.advertiseService("save", &OctreeBuilder::onSave, this);
  reset_srv_ = pnh_.advertiseService("reset", &OctreeBuilder::onReset, this);
  clear_box_srv_ = pnh_.advertiseService("clear_bbx", &OctreeBuilder::onClearBox, this);
  // Public names, as octomap_server's: octomap_saver asks for "octomap_binary" / "octomap_full".
  binary_srv_ = nh_.advertiseService("octomap_binary", &OctreeBuilder::onGetBinary, this);
  full_srv_ = nh_.advertiseService("octomap_full", &OctreeBuilder::onGetFull, this);
  // Calls back at once with the ~sensor_model/* rosparams, which readBuilderNodeConfig validated.
  reconfigure_.setCallback([this](OctreeBuilderConfig& c, std::uint32_t level) { onReconfigure(c, level); });
  if (config_.publish_rate_hz > 0.)
    publish_timer_ = nh_.createTimer(ros::Duration(1.0 / config_.publish_rate_hz), &OctreeBuilder::onPublishTimer, this);
  else  // a map held while clouds waited goes out even if no cloud follows (wall time: a bag's clock stops)
    hold_timer_ = nh_.createWallTimer(ros::WallDuration(kMaxHoldS), [this](const ros::WallTimerEvent&) {
      if (dirty_)
        publishMaps();
    });
  last_now_ = ros::Time::now();
  clock_check_timer_ = nh_.createWallTimer(ros::WallDuration(0.05), &OctreeBuilder::onClockCheck, this);
  diagnostics_timer_ = nh_.createWallTimer(ros::WallDuration(1.0), &OctreeBuilder::onDiagnosticsTimer, this);
  publishMaps();  // latched empty map: subscribers know the builder is up and its resolution
  ROS_INFO("octree_builder: listening on %s; ~save confined to %s; %s", cloud_sub_.getTopic().c_str(), save_dir_.c_str(),
           config_.toString().c_str());
}

void OctreeBuilder::onCloud(const sensor_msgs::PointCloud2ConstPtr& cloud)
{
  geometry_msgs::TransformStamped t;
  try
  {
    t = tf_buffer_.lookupTransform(config_.frame_id, cloud->header.frame_id, cloud->header.stamp);
  }
  catch (const tf2::TransformException& e)
  {
    ++dropped_;
    ROS_WARN_THROTTLE(5.0, "octree_builder: dropped %zu cloud(s) so far: %s", dropped_, e.what());
    return;
  }
  const auto& o = t.transform.translation;
  last_cloud_frame_ = cloud->header.frame_id;
  if (!jump_gate_.accept(octomap::point3d(o.x, o.y, o.z), cloud->header.stamp.toSec()))
  {
    ROS_WARN_THROTTLE(1.0, "octree_builder: refused %zu cloud(s) so far: the sensor jumped %.2f m since the previous "
                      "cloud (> ~max_pose_jump_m %.2f m), a tf glitch",
                      jump_gate_.refused(), jump_gate_.lastJumpM(), config_.max_pose_jump_m);
    return;
  }
  try
  {
    const octomath::Pose6D pose = toPose(t.transform);
    cloudToPoints(*cloud, pose, &points_);
    DepthFrame frame;
    bool as_image = false;
    if (config_.integrator.scheme == IntegrationScheme::kProjective)
    {
      std::string why;
      as_image = organisedDepthFrame(packedCloudOf(*cloud), pose, &depth_, &frame, &why);
      if (!as_image)
        ROS_WARN_THROTTLE(10.0, "octree_builder: integration_scheme projective, but a cloud from '%s' is ray cast: %s",
                          cloud->header.frame_id.c_str(), why.c_str());
    }
    const IntegrationStats s = integrateTracked(octomap::point3d(o.x, o.y, o.z), as_image ? &frame : nullptr);
    if (changes_pub_.getNumSubscribers() > 0)
      changes_pub_.publish(changedCellsCloud(changes_, *tree_, config_.frame_id, cloud->header.stamp));
    ++integrated_;
    dirty_ = true;
    last_stamp_ = cloud->header.stamp;
    ROS_DEBUG("octree_builder: cloud %zu: %zu points, %zu endpoint voxels, %zu free, %.1f ms", integrated_,
              s.input_points, s.unique_endpoints, s.free_updates, s.prepare_ms + s.cast_ms + s.sort_ms + s.update_ms);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_ERROR_THROTTLE(5.0, "octree_builder: skipped a cloud from '%s': %s", cloud->header.frame_id.c_str(), e.what());
    return;
  }
  if (config_.publish_rate_hz <= 0. && caughtUp(cloud->header.stamp))
    publishMaps();
}

bool OctreeBuilder::caughtUp(const ros::Time& stamp) const
{
  // Serialising a 2 cm aisle map costs about as much as integrating a QVGA cloud: a builder that
  // publishes after every cloud while clouds wait falls further behind at each one (the live
  // bench's lag grew to 1 s). Behind, it integrates the waiting clouds and publishes once caught
  // up, and at least every kMaxHoldS so a map still goes out.
  const ros::Time now = ros::Time::now();
  return (now - stamp).toSec() <= kBehindS || (now - last_publication_).toSec() >= kMaxHoldS ||
         now < last_publication_;
}

IntegrationStats OctreeBuilder::integrateTracked(const octomap::point3d& origin, const DepthFrame* frame)
{
  // Tracking costs a little per updated voxel: only while someone listens.
  const bool track = changes_pub_.getNumSubscribers() > 0;
  // The changed region costs a pass over the points and two walks over the box's surface.
  const bool bounds = octomap_changes_pub_.getNumSubscribers() > 0 || delta_pub_.getNumSubscribers() > 0;
  if (bounds)
    changed_bounds_.beforeScan(points_, origin, integrator_.config(), *tree_);
  else
    changed_bounds_.markAll();
  IntegrationStats s;
  try
  {
    // The changed bounds above hold for both: projective frees voxels between the sensor and the
    // points too (up to a voxel's footprint beside them, inside the bounds' 8-voxel widening).
    s = frame ? integrator_.integrate(*frame, *tree_, track ? &changes_ : nullptr)
              : integrator_.integrate(points_, origin, *tree_, track ? &changes_ : nullptr);
  }
  catch (const std::invalid_argument&)
  {
    changed_bounds_.afterScan(*tree_, false);  // refused before touching the tree
    throw;
  }
  if (bounds)
    changed_bounds_.afterScan(*tree_);
  return s;
}

void OctreeBuilder::onDropped(const sensor_msgs::PointCloud2ConstPtr& cloud,
                              tf2_ros::filter_failure_reasons::FilterFailureReason why)
{
  ++dropped_;
  ROS_WARN_THROTTLE(5.0, "octree_builder: dropped %zu cloud(s) so far: no transform from '%s' to '%s' at t=%.3f (%s)",
                    dropped_, cloud->header.frame_id.c_str(), config_.frame_id.c_str(), cloud->header.stamp.toSec(),
                    reasonText(why));
}

void OctreeBuilder::onClockCheck(const ros::WallTimerEvent&)
{
  const ros::Time now = ros::Time::now();
  // tf2's listener clears its buffer when time goes back, but a tf message of the previous pass
  // that arrives after that clear is "newest" again, and tf2 then refuses every new transform as
  // older than newest minus the cache time (TF_OLD_DATA) for a cache length. So: clear whenever
  // the buffer holds data from the future.
  ros::Time newest;
  if (!last_cloud_frame_.empty())
  {
    try
    {
      newest = tf_buffer_.lookupTransform(config_.frame_id, last_cloud_frame_, ros::Time(0)).header.stamp;
    }
    catch (const tf2::TransformException&)
    {
    }
  }
  const bool back = now < last_now_, stale = newest > now + ros::Duration(kFutureTfS);
  if (back || stale)
  {
    tf_buffer_.clear();
    tf_filter_.clear();  // clouds stamped in the "future" would wait for their transform
    jump_gate_.reset();
    if (back)
      ROS_WARN("octree_builder: time jumped back %.3f s (a bag loop?): tf buffer and cloud queue cleared",
               (last_now_ - now).toSec());
    else
      ROS_WARN("octree_builder: tf data %.3f s in the future (from before a jump back in time): tf buffer and "
               "cloud queue cleared", (newest - now).toSec());
  }
  last_now_ = now;
}

void OctreeBuilder::onDiagnosticsTimer(const ros::WallTimerEvent&)
{
  BuilderCounters now;
  now.integrated = integrated_;
  now.dropped = dropped_;
  now.refused = jump_gate_.refused();
  now.tree_nodes = tree_->size();
  now.resolution_m = tree_->getResolution();
  diagnostics_pub_.publish(builderDiagnostics(ros::this_node::getName() + ": integration", now, last_reported_,
                                              ros::Time::now()));
  last_reported_ = now;
}

void OctreeBuilder::onPublishTimer(const ros::TimerEvent&)
{
  if (dirty_)
    publishMaps();
}

bool OctreeBuilder::mapMessage(bool binary, octomap_compat_msgs::Octomap* msg) const
{
  msg->header.frame_id = config_.frame_id;
  msg->header.stamp = last_stamp_.isZero() ? ros::Time::now() : last_stamp_;
  std::string error;
  if (treeToMsg(*tree_, binary, msg, &error))
    return true;
  ROS_ERROR_THROTTLE(5.0, "octree_builder: cannot serialise the %s map: %s", binary ? "binary" : "full", error.c_str());
  return false;
}

void OctreeBuilder::publishMaps()
{
  last_publication_ = ros::Time::now();
  // One stamp for the maps and their changes message: the detector pairs them by it.
  const ros::Time stamp = last_stamp_.isZero() ? ros::Time::now() : last_stamp_;
  publishChanges(stamp);
  publishMap(binary_pub_, true, stamp, &binary_stale_);
  publishMap(full_pub_, false, stamp, &full_stale_);
  if (markers_pub_.getNumSubscribers() > 0)  // only build the cubes when RViz is watching
    markers_pub_.publish(occupiedCellMarkers(*tree_, config_.frame_id, stamp));
  dirty_ = false;
}

void OctreeBuilder::publishMap(const ros::Publisher& pub, bool binary, const ros::Time& stamp, bool* stale)
{
  octomap_compat_msgs::Octomap msg;
  *stale = pub.getNumSubscribers() == 0;
  if (*stale || !mapMessage(binary, &msg))
    return;
  msg.header.stamp = stamp;
  pub.publish(msg);
}

void OctreeBuilder::onMapSubscriber(bool binary)
{
  // Called from the spinner thread, as the cloud callbacks: the tree is not being written.
  bool* stale = binary ? &binary_stale_ : &full_stale_;
  if (*stale)
    publishMap(binary ? binary_pub_ : full_pub_, binary, last_stamp_.isZero() ? ros::Time::now() : last_stamp_,
               stale);
}

void OctreeBuilder::publishChanges(const ros::Time& stamp)
{
  bool all = false;
  const std::vector<KeyBounds> boxes = changed_bounds_.take(&all);
  scd_msgs::OctomapDelta delta;
  delta.changes = changesMessage(boxes, all, stamp);
  octomap_changes_pub_.publish(delta.changes);
  // The encoder leaves out what it sent before; a publication it does not see (nobody listens, or
  // a full one) may change that, so it forgets, and receivers start from a later full map.
  if (delta_pub_.getNumSubscribers() == 0 || delta.changes.full)
    delta_encoder_.reset();
  if (delta_pub_.getNumSubscribers() == 0)
    return;  // extracting the nodes costs a walk over the changed cells
  delta.cell_depth = static_cast<std::uint8_t>(tree_->getTreeDepth() - kDeltaCellLevels);
  if (!delta.changes.full)
    deltaToMsg(delta_encoder_.extract(*tree_, boxes), &delta);
  delta_pub_.publish(delta);
}

scd_msgs::OctomapChanges OctreeBuilder::changesMessage(const std::vector<KeyBounds>& boxes, bool all,
                                                       const ros::Time& stamp)
{
  scd_msgs::OctomapChanges changes;
  changes.header.frame_id = config_.frame_id;
  changes.header.stamp = stamp;
  changes.resolution = tree_->getResolution();
  changes.sequence = ++publications_;
  for (const KeyBounds& box : boxes)
  {
    const AxisBox m = toMetres(*tree_, box);
    scd_msgs::AxisAlignedBox out;
    out.min.x = m.min.x();
    out.min.y = m.min.y();
    out.min.z = m.min.z();
    out.max.x = m.max.x();
    out.max.y = m.max.y();
    out.max.z = m.max.z();
    changes.boxes.push_back(out);
  }
  changes.full = all || changes.sequence == 1;  // the first map: nothing earlier to build on
  return changes;
}

bool OctreeBuilder::saveToConfiguredPath()
{
  std::string error;
  if (!writeOcTreeFile(*tree_, config_.save_path, &error))
  {
    ROS_ERROR("octree_builder: %s", error.c_str());
    return false;
  }
  ROS_INFO("octree_builder: saved %zu nodes to %s", tree_->size(), config_.save_path.c_str());
  return true;
}

bool OctreeBuilder::onSave(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  // Read at call time, so `rosparam set ~save_path` picks the next file without a restart; so
  // anyone can set it, and it is confined to ~save_dir.
  const std::string requested = pnh_.param("save_path", config_.save_path);
  std::string path, error;
  try
  {
    path = confinePath(requested, save_dir_);
    res.success = writeOcTreeFile(*tree_, path, &error);
  }
  catch (const PathError& e)
  {
    res.success = false;
    error = std::string("~save_path refused: ") + e.what();
  }
  res.message = res.success ? path : error;
  if (res.success)
    ROS_INFO("octree_builder: saved %zu nodes (%zu clouds) to %s", tree_->size(), integrated_, path.c_str());
  else
    ROS_ERROR("octree_builder: ~save failed: %s", error.c_str());
  return true;
}

bool OctreeBuilder::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&)
{
  tree_->clear();
  changed_bounds_.markAll();
  integrated_ = 0;
  dirty_ = true;
  publishMaps();
  ROS_INFO("octree_builder: map reset");
  return true;
}

bool OctreeBuilder::onGetBinary(octomap_compat_msgs::GetOctomap::Request&,
                                octomap_compat_msgs::GetOctomap::Response& res)
{
  return mapMessage(true, &res.map);
}

bool OctreeBuilder::onGetFull(octomap_compat_msgs::GetOctomap::Request&, octomap_compat_msgs::GetOctomap::Response& res)
{
  return mapMessage(false, &res.map);
}

bool OctreeBuilder::onClearBox(octomap_compat_msgs::BoundingBoxQuery::Request& req,
                               octomap_compat_msgs::BoundingBoxQuery::Response&)
{
  const octomap::point3d lo(req.min.x, req.min.y, req.min.z), hi(req.max.x, req.max.y, req.max.z);
  std::size_t removed = 0;
  try
  {
    changed_bounds_.markAll();  // a box clear is rare: the detector compares in full after it
    removed = clearBox(*tree_, lo, hi);
  }
  catch (const std::invalid_argument& e)
  {
    // The response has no field for it; roscpp logs an exception's text and sends it to the caller.
    throw std::invalid_argument(std::string("clear_bbx refused: ") + e.what());
  }
  dirty_ = true;
  publishMaps();
  ROS_INFO("octree_builder: ~clear_bbx [%.3f, %.3f, %.3f] .. [%.3f, %.3f, %.3f] m: %zu known voxels now unknown", lo.x(),
           lo.y(), lo.z(), hi.x(), hi.y(), hi.z(), removed);
  return true;
}

void OctreeBuilder::onReconfigure(OctreeBuilderConfig& c, std::uint32_t)
{
  try
  {
    integrator_.setSensorModel(toSensorModel(c));
  }
  catch (const std::invalid_argument& e)
  {
    ROS_ERROR("octree_builder: sensor model update refused, the old one stays: %s", e.what());
    fromSensorModel(integrator_.config().sensor_model, &c);  // so the server reports the model in force
    return;
  }
  integrator_.applySensorModel(*tree_);
  changed_bounds_.markAll();  // the new clamps may change any leaf
  config_.integrator.sensor_model = integrator_.config().sensor_model;
  ROS_INFO("octree_builder: sensor model: %s", integrator_.config().toString().c_str());
}

}  // namespace builder
}  // namespace spatial_change_detection
