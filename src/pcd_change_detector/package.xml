<?xml version="1.0"?>
<package format="3">
  <name>pcd_change_detector</name>
  <version>0.1.0</version>
  <description>
    The dissertation's first prototype (its section 4.2), kept as the evaluation's baseline for the
    exceeding class: two PCD files (model, target) are compared with PCL's
    OctreePointCloudChangeDetector, the new points are filtered by RANSAC plane segmentation and
    grouped by Euclidean clustering; each cluster is written as a PCD plus a JSON summary.
    It only finds exceeding objects, by design.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>libpcl-all-dev</depend>

  <test_depend>gtest</test_depend>
</package>
