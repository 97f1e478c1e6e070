// Camera poses of a live pass, from tf, for the head-on test on missing clusters (incidence.h).
#ifndef SPATIAL_CHANGE_DETECTION_NODE_CAMERA_VIEWS_H
#define SPATIAL_CHANGE_DETECTION_NODE_CAMERA_VIEWS_H

#include <string>
#include <vector>

#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "scd_core/incidence.h"

namespace spatial_change_detection
{
/// Samples the camera frame's pose in the fixed frame on ROS time (sim time on a bag) and keeps
/// the spaced-apart ones (CameraViewSet).
class CameraViewTracker
{
public:
  CameraViewTracker(ros::NodeHandle nh, const std::string& fixed_frame, const std::string& camera_frame);
  const std::vector<CameraView>& views() const { return views_.views(); }

private:
  void sample(const ros::TimerEvent& event);

  std::string fixed_frame_, camera_frame_;
  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;
  ros::Timer timer_;
  CameraViewSet views_;
  bool told_missing_ = false;
};

}  // namespace spatial_change_detection

#endif
