<?xml version="1.0"?>
<package format="3">
  <name>scd_core</name>
  <version>0.1.0</version>
  <description>
    The ROS-free core of spatial change detection: octree vs octree and regions vs octree
    comparison, clustering, the fast ray-casting octree integrator, and the `detect` CLI.
    Depends on liboctomap and yaml-cpp only; no header includes ROS (CMake checks it).
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>octomap</depend>
  <depend>yaml-cpp</depend>

  <test_depend>gtest</test_depend>
  <test_depend>libpcl-all-dev</test_depend>
</package>
