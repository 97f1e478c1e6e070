<?xml version="1.0"?>
<package format="3">
  <name>octomap_compat_msgs</name>
  <version>0.1.0</version>
  <description>
    Messages wire-compatible with octomap_msgs (same definitions, same MD5 sums) under a name of
    their own, for Debian's ROS 1, which ships no octomap_msgs. A workspace that also has the real
    octomap_msgs keeps working: the names never clash, and the topics interoperate.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>

  <test_depend>rosunit</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
