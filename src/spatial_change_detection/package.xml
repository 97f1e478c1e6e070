<?xml version="1.0"?>
<package format="3">
  <name>spatial_change_detection</name>
  <version>0.1.0</version>
  <description>
    Finds where a target OctoMap octree disagrees with a model (a reference octree, or free and
    occupied regions): exceeding and missing inconsistencies, clustered, with centre, volume and
    bounds. The detector and octree builder nodes and their ROS adapters over scd_core.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>diagnostic_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>geometry_msgs</depend>
  <depend>message_filters</depend>
  <depend>octomap</depend>
  <depend>octomap_compat_msgs</depend>
  <depend>roscpp</depend>
  <depend>scd_core</depend>
  <depend>scd_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>

  <test_depend>genpy</test_depend>
  <test_depend>octomap_file_tools</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>scenario_sim</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>scd_common</test_depend>
</package>
