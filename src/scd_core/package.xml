<?xml version="1.0"?>
<package format="3">
  <name>scd_core</name>
  <version>0.1.0</version>
  <description>
    The ROS-free core of spatial change detection: octree vs octree and regions vs octree
    comparison, clustering, the fast ray-casting octree integrator, and the `detect` and
    `build_octree` CLIs. The libraries depend on liboctomap and yaml-cpp only; no header includes
    ROS (CMake checks it); only build_octree's bag reader uses rosbag_storage and message headers.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>octomap</depend>
  <depend>yaml-cpp</depend>

  <!-- Only the build_octree CLI's bag reader (a private target) uses these; no installed header
       includes them, so nothing is exported. -->
  <build_depend>geometry_msgs</build_depend>
  <build_depend>rosbag_storage</build_depend>
  <build_depend>rostime</build_depend>
  <build_depend>sensor_msgs</build_depend>
  <build_depend>tf2</build_depend>
  <build_depend>tf2_msgs</build_depend>
  <exec_depend>rosbag_storage</exec_depend>
  <exec_depend>rostime</exec_depend>
  <exec_depend>tf2</exec_depend>

  <test_depend>gtest</test_depend>
  <test_depend>libpcl-all-dev</test_depend>
</package>
