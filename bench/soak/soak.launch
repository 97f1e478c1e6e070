<?xml version="1.0"?>
<!-- The live chain a soak run keeps busy (bench/soak/soak.py starts it): a looping bag ->
     depth_image_proc -> octree_builder -> detector (model from a file, target live) -> World
     Model bridge. Only the launch files a user runs, with the soak's arguments. -->
<launch>
  <arg name="bag" doc="recording to loop (absolute path, OpenNI2 layout: make_scenario's output)"/>
  <arg name="model_file" doc="model octree (.ot) the live map is compared with"/>
  <arg name="journal" doc="World Model update journal the bridge writes"/>
  <arg name="resolution" default="0.02" doc="octree leaf size [m]"/>

  <include file="$(dirname)/../../launch/build_octree.launch">
    <arg name="bag" value="$(arg bag)"/>
    <arg name="loop" value="true"/>
    <arg name="resolution" value="$(arg resolution)"/>
  </include>
  <include file="$(dirname)/../../launch/detect.launch">
    <arg name="model_file" value="$(arg model_file)"/>
    <arg name="target_topic" value="/octomap_full"/>
  </include>
  <include file="$(dirname)/../../launch/wm_bridge.launch">
    <arg name="journal" value="$(arg journal)"/>
  </include>
</launch>
