<?xml version="1.0"?>
<package format="3">
  <name>wm_json_bridge</name>
  <version>0.1.0</version>
  <description>
    The logistic World Model as a JSON scene graph (schema, validation, world poses, bounding
    volumes), free/occupied regions and simulator scenes generated from it, and the bridge node
    that turns spatial_change_detection inconsistencies into JSON World Model update documents,
    attributed to model objects, deduplicated and written to a durable journal.
  </description>
  <maintainer email="dev@example.com">SCD developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <buildtool_depend>python3-setuptools</buildtool_depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>scd_msgs</exec_depend>
  <exec_depend>scd_common</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-jsonschema</exec_depend>

  <test_depend>geometry_msgs</test_depend>
  <test_depend>rostest</test_depend>
  <exec_depend>scenario_sim</exec_depend>
  <test_depend>python3-hypothesis</test_depend>
  <test_depend>python3-pytest</test_depend>
  <!-- fleet.test runs launch/fleet.launch -->
  <test_depend>spatial_change_detection</test_depend>
  <test_depend>octomap_file_tools</test_depend>
  <test_depend>scd_core</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>nodelet</test_depend>
  <test_depend>depth_image_proc</test_depend>
  <test_depend>rosnode</test_depend>
</package>
