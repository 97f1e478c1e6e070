// detector_node: see DetectorNode and the package README for topics and parameters.
#include <stdexcept>

#include <ros/ros.h>

#include "detector_node.h"
#include "spatial_change_detection/master_reconnect.h"
#include "../common/node_help.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "detector_node");
  if (spatial_change_detection::printedHelp(argc, argv, "spatial_change_detection", "detector_node",
                                            "Compares a target octree with a model octree or with free/occupied "
                                            "regions and publishes the inconsistencies (~inconsistencies, ~markers)."))
    return 0;
  try
  {
    spatial_change_detection::DetectorNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    spatial_change_detection::MasterReconnect reconnect(ros::NodeHandle{});  // a roscore restart
    ros::spin();
  }
  catch (const std::invalid_argument& e)
  {
    ROS_FATAL("detector_node: %s", e.what());
    return 1;
  }
  return 0;
}
