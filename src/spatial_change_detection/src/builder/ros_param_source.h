/**
 * @file ros_param_source.h
 * @brief ParamSource over a ros::NodeHandle (the node's private namespace).
 */
#ifndef SPATIAL_CHANGE_DETECTION_BUILDER_ROS_PARAM_SOURCE_H
#define SPATIAL_CHANGE_DETECTION_BUILDER_ROS_PARAM_SOURCE_H

#include <string>
#include <vector>

#include <ros/node_handle.h>

#include "scd_core/builder/builder_params.h"

namespace spatial_change_detection
{
namespace builder
{
/** Reads rosparams relative to nh; absent ones give the fallback. */
class RosParamSource : public ParamSource
{
public:
  explicit RosParamSource(const ros::NodeHandle& nh) : nh_(nh) {}
  double getDouble(const std::string& n, double f) override { return nh_.param(n, f); }
  int getInt(const std::string& n, int f) override { return nh_.param(n, f); }
  bool getBool(const std::string& n, bool f) override { return nh_.param(n, f); }
  std::string getString(const std::string& n, const std::string& f) override { return nh_.param(n, f); }
  std::vector<double> getDoubleList(const std::string& n, const std::vector<double>& f) override
  {
    std::vector<double> v;
    return nh_.getParam(n, v) ? v : f;
  }

private:
  ros::NodeHandle nh_;
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_BUILDER_ROS_PARAM_SOURCE_H
