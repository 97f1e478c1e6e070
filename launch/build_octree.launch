<?xml version="1.0"?>
<!-- Play a recording back and build its octree, as octomap_server would (SPEC §2 items 2-3):
     launch/playback.launch (rosbag play + depth_image_proc -> /camera/depth_registered/points)
     + octree_builder_node (-> octomap_binary / octomap_full, ~save, ~reset).

     roslaunch launch/build_octree.launch bag:=$PWD/x.bag save_path:=$PWD/x.ot save_on_exit:=true exit_at_end:=true
     rosservice call /octree_builder/save     # any time: writes ~save_path -->
<launch>
  <!-- bag to play (absolute path) -->
  <arg name="bag"/>
  <!-- playback speed factor (rosbag play -r); the builder keeps up with 1.0 at QVGA/VGA -->
  <arg name="rate" default="1.0"/>
  <!-- shut everything down when the bag ends (with save_on_exit: a one-shot bag -> file) -->
  <arg name="exit_at_end" default="false"/>
  <!-- builder parameters (every one commented there); the args below override some of them -->
  <arg name="config" default="$(dirname)/../config/builder.yaml"/>
  <!-- leaf size [m] -->
  <arg name="resolution" default="0.05"/>
  <!-- searchable-space YAML (frame_id, min, max): only this box is built; "" = everything -->
  <arg name="searchable_space_file" default=""/>
  <!-- file for ~save and save_on_exit: .ot (full) or .bt (binary) -->
  <arg name="save_path" default="$(env PWD)/octree.ot"/>
  <!-- write save_path when the launch ends -->
  <arg name="save_on_exit" default="false"/>
  <!-- cloud topic to integrate (playback.launch's output) -->
  <arg name="cloud" default="/camera/depth_registered/points"/>
  <!-- start RViz with config/octree.rviz -->
  <arg name="rviz" default="false"/>

  <!-- XYZ clouds are enough for the octree (rgb:=false skips the RGB synchroniser) -->
  <include file="$(dirname)/playback.launch">
    <arg name="bag" value="$(arg bag)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="exit_at_end" value="$(arg exit_at_end)"/>
    <arg name="rgb" value="false"/>
  </include>

  <node pkg="spatial_change_detection" type="octree_builder_node" name="octree_builder" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="resolution" value="$(arg resolution)"/>
    <param name="searchable_space_file" value="$(arg searchable_space_file)"/>
    <param name="save_path" value="$(arg save_path)"/>
    <param name="save_on_shutdown" value="$(arg save_on_exit)"/>
    <remap from="cloud_in" to="$(arg cloud)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="octree_rviz" args="-d $(dirname)/../config/octree.rviz"/>
</launch>
