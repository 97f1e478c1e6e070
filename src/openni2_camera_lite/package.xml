<?xml version="1.0"?>
<package format="3">
  <name>openni2_camera_lite</name>
  <version>0.1.0</version>
  <description>
    A small OpenNI2 camera driver (ASUS Xtion PRO LIVE, Kinect, PrimeSense) on Debian's
    libopenni2: publishes rgb/image_raw, depth_registered/image_raw (hardware registration) and
    their camera_info with the openni2_camera topic names, through image_transport, with
    intrinsics from camera_info_manager (~camera_info_url). Exits with a clear message when no
    device is present. Its launch file publishes the fixed camera frames with tf2_ros.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>camera_info_manager</depend>
  <depend>image_transport</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>libopenni2-dev</depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <!-- static_transform_publisher in launch/camera_frames.launch (Debian: tf2-tools) -->
  <exec_depend>tf2_ros</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-scipy</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
</package>
