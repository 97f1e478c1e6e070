<?xml version="1.0"?>
<package format="3">
  <name>scd_msgs</name>
  <version>0.1.0</version>
  <description>
    Messages and services of spatial change detection: the detector's Inconsistency and
    InconsistencyArray, and the FilePath service of the region tools. On their own so that Python
    packages and other projects can use them without the C++ detector package.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>

  <test_depend>python3-pytest</test_depend>
</package>
