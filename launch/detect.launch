<?xml version="1.0"?>
<!-- The spatial change detector (SPEC §3), either mode, with optional file publishers and RViz.
     Octree mode, model and target from files:
       roslaunch launch/detect.launch model_file:=$(pwd)/model.bt target_file:=$(pwd)/target.bt
     Octree mode, live target from launch/build_octree.launch running beside it (it publishes
     /octomap_full and /octomap_binary):
       roslaunch launch/detect.launch model_file:=$(pwd)/model.ot target_topic:=/octomap_full
     Regions mode:
       roslaunch launch/detect.launch mode:=regions regions_file:=$(pwd)/config/regions_example.yaml target_file:=$(pwd)/target.ot
     (spatial_change_detection launch_examples.test launches each example; it must get its maps) -->
<launch>
  <arg name="mode" default="octree" doc="octree (model octree vs target octree) or regions (regions vs target octree)"/>
  <arg name="model_topic" default="/model_octomap" doc="model octree topic (octomap_compat_msgs/Octomap, binary or full; octree mode)"/>
  <arg name="target_topic" default="/target_octomap" doc="target octree topic (octomap_compat_msgs/Octomap, binary or full)"/>
  <arg name="model_file" default="" doc=".ot/.bt file published latched on model_topic; empty = something else publishes it"/>
  <arg name="target_file" default="" doc=".ot/.bt file published latched on target_topic; empty = something else publishes it"/>
  <arg name="fixed_frame" default="world" doc="REP 105 fixed frame of the octrees (map on a mobile robot, world for a fixed arm); also the frame of the file publishers"/>
  <arg name="regions_file" default="" doc="regions YAML loaded into regions_namespace (regions mode); empty = already on the parameter server"/>
  <arg name="regions_namespace" default="/regions" doc="parameter namespace of the regions (regions mode)"/>
  <arg name="searchable_file" default="" doc="searchable-space YAML {frame_id, min, max} [m]; empty = compare all space (or set it in rqt_reconfigure)"/>
  <arg name="config" default="$(dirname)/../config/detector.yaml" doc="parameter file (every parameter, commented)"/>
  <arg name="semantics" default="robust" doc="robust (config/detector.yaml: pose tolerance, probability margins) or spec (SPEC section 3 exactly: config/detector_spec.yaml on top)"/>
  <arg name="profile" default="robot" doc="robot (moving robot: pose-error tolerance 0.04 m) or fixed-camera (one static camera pose: tolerance 0, config/detector_fixed_camera.yaml on top)"/>
  <arg name="rviz" default="false" doc="start RViz with config/detector.rviz"/>

  <rosparam if="$(eval regions_file != '')" command="load" file="$(arg regions_file)" ns="$(arg regions_namespace)"/>

  <node if="$(eval model_file != '' and mode == 'octree')" pkg="octomap_file_tools" type="file2octomap_msg"
        name="model_publisher" args="$(eval model_file + (' --frame-id ' + fixed_frame if fixed_frame else ''))" output="screen">
    <remap from="octomap" to="$(arg model_topic)"/>
  </node>
  <node if="$(eval target_file != '')" pkg="octomap_file_tools" type="file2octomap_msg"
        name="target_publisher" args="$(eval target_file + (' --frame-id ' + fixed_frame if fixed_frame else ''))" output="screen">
    <remap from="octomap" to="$(arg target_topic)"/>
  </node>

  <node pkg="spatial_change_detection" type="detector_node" name="detector" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam if="$(eval profile == 'fixed-camera')" command="load" file="$(dirname)/../config/detector_fixed_camera.yaml"/>
    <rosparam if="$(eval semantics == 'spec')" command="load" file="$(dirname)/../config/detector_spec.yaml"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="regions_namespace" value="$(arg regions_namespace)"/>
    <param name="searchable_file" value="$(arg searchable_file)"/>
    <param name="fixed_frame" value="$(arg fixed_frame)"/>
    <remap from="model_octomap" to="$(arg model_topic)"/>
    <remap from="target_octomap" to="$(arg target_topic)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="detector_rviz" args="-d $(dirname)/../config/detector.rviz"/>
</launch>
