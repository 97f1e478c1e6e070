<?xml version="1.0"?>
<package format="3">
  <name>scenario_sim</name>
  <version>0.1.0</version>
  <description>
    Simulated RGB-D recordings of the STAMINA kitting supermarket: scenes from YAML (racks, small
    boxes, pallets, people, robots), an Xtion/Kinect depth noise model, arm-sweep and aisle
    trajectories, written as rosbags with the OpenNI2 topic layout plus ground truth.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>scd_common</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>tf2_py</test_depend>
  <test_depend>depth_image_proc</test_depend>
  <test_depend>nodelet</test_depend>
</package>
