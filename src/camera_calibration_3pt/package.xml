<?xml version="1.0"?>
<package format="3">
  <name>camera_calibration_3pt</name>
  <version>0.1.0</version>
  <description>
    Three-phase calibration of an arm-mounted camera (ee_link -> camera_link): touch three points
    of a plane with the tool tip (phase 1), click the same points in the camera's cloud (phase 2),
    solve a least-squares rigid transform (phase 3) and publish it as a static transform.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>scd_common</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>depth_image_proc</exec_depend>
  <exec_depend>nodelet</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rostest</test_depend>
</package>
