<?xml version="1.0"?>
<!-- The live chain of `make demo`: octree files -> detector_node -> wm_json_bridge -> journal.
     roslaunch launch/demo.launch mode:=octree model_file:=$(pwd)/before.ot target_file:=$(pwd)/after.ot
     roslaunch launch/demo.launch mode:=regions regions_file:=$(pwd)/regions.yaml target_file:=$(pwd)/after.ot -->
<launch>
  <arg name="mode" default="octree" doc="octree (model octree vs target octree) or regions (World Model regions vs target octree)"/>
  <arg name="model_file" default="" doc="model .bt/.ot file (octree mode)"/>
  <arg name="target_file" doc="target .bt/.ot file to compare"/>
  <arg name="regions_file" default="" doc="regions YAML, e.g. from rosrun wm_json_bridge wm_to_regions (regions mode)"/>
  <arg name="world_model" default="$(dirname)/../config/world_model_example.json" doc="World Model JSON the updates are attributed to"/>
  <arg name="journal" default="$(env HOME)/.ros/wm_json_bridge/demo_updates.jsonl" doc="journal of JSON update documents (JSON Lines)"/>
  <arg name="rviz" default="false" doc="show the markers in RViz"/>

  <include file="$(dirname)/detect.launch">
    <arg name="mode" value="$(arg mode)"/>
    <arg name="model_file" value="$(arg model_file)"/>
    <arg name="target_file" value="$(arg target_file)"/>
    <arg name="regions_file" value="$(arg regions_file)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <include file="$(dirname)/wm_bridge.launch">
    <arg name="model" value="$(arg world_model)"/>
    <arg name="journal" value="$(arg journal)"/>
    <arg name="report_min_cycles" value="1"/>  <!-- finished files: the detector runs one cycle -->
  </include>
</launch>
