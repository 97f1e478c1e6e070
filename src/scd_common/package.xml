<?xml version="1.0"?>
<package format="3">
  <name>scd_common</name>
  <version>0.1.0</version>
  <description>
    ROS-free Python helpers shared by the workspace's Python packages: axis-aligned boxes,
    rotations and rigid transforms (on scipy's Rotation), atomic durable file writes, and a PCD
    reader/writer.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>

  <test_depend>python3-hypothesis</test_depend>
  <!-- scd_common.testing.roscore starts a private master for the roscore-restart tests -->
  <test_depend>roslib</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
