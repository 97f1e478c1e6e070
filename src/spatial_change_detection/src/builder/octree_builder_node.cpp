// octree_builder_node: point clouds + tf -> OctoMap (see octree_builder.h for the ROS API).
#include <ros/ros.h>

#include "spatial_change_detection/builder/octree_builder.h"
#include "spatial_change_detection/master_reconnect.h"
#include "ros_param_source.h"
#include "../common/node_help.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "octree_builder");
  if (spatial_change_detection::printedHelp(argc, argv, "spatial_change_detection", "octree_builder_node",
                                            "Integrates point clouds (cloud_in, placed by tf) into an octree and "
                                            "publishes it as octomap_server does (octomap_binary, octomap_full)."))
    return 0;
  ros::NodeHandle nh, pnh("~");
  namespace sb = spatial_change_detection::builder;
  sb::BuilderNodeConfig config;
  try
  {
    sb::RosParamSource params(pnh);
    config = sb::readBuilderNodeConfig(params);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("octree_builder: bad parameters: %s", e.what());
    return 1;
  }
  sb::OctreeBuilder builder(nh, pnh, config);
  spatial_change_detection::MasterReconnect reconnect(nh);  // a roscore restart
  ros::spin();
  if (config.save_on_shutdown)
    return builder.saveToConfiguredPath() ? 0 : 1;
  return 0;
}
