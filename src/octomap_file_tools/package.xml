<?xml version="1.0"?>
<package format="3">
  <name>octomap_file_tools</name>
  <version>0.1.0</version>
  <description>
    octomap_msg2file and file2octomap_msg: save OctoMap messages to .ot/.bt files and publish files
    as messages, with validated headers and bodies, atomic writes and .bt/.ot conversion.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>octomap_compat_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>scd_common</exec_depend>

  <test_depend>octomap</test_depend>
  <test_depend>python3-hypothesis</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>std_msgs</test_depend>
</package>
