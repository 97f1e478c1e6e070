<?xml version="1.0"?>
<package format="3">
  <name>region_definition_tool</name>
  <version>0.1.0</version>
  <description>
    RViz tools to set up spatial change detection: the searchable-space box (two corner handles),
    free/occupied regions (centre and corner handles, context menu, ROS params + YAML), and
    merge_clouds, which turns a bag into one voxel-filtered world-frame cloud as a backdrop.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>interactive_markers</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>tf2_py</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>scd_msgs</exec_depend>
  <exec_depend>scd_common</exec_depend>

  <test_depend>python3-hypothesis</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rostest</test_depend>
</package>
