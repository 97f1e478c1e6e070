<?xml version="1.0"?>
<package format="3">
  <name>openni2_camera_lite</name>
  <version>0.1.0</version>
  <description>
    A small OpenNI2 camera driver (ASUS Xtion PRO LIVE, Kinect, PrimeSense) on Debian's
    libopenni2: publishes rgb/image_raw, depth_registered/image_raw (hardware registration) and
    their camera_info with the openni2_camera topic names. Exits with a clear message when no
    device is present.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>libopenni2-dev</depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>tf2_ros</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
