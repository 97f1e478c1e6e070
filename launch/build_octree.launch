<?xml version="1.0"?>
<!-- Play a recording back and build its octree, as octomap_server would (SPEC §2 items 2-3):
     launch/playback.launch (rosbag play + depth_image_proc -> /camera/depth_registered/points)
     + octree_builder_node (-> octomap_binary / octomap_full, ~save, ~reset).

     roslaunch launch/build_octree.launch bag:=$PWD/x.bag save_path:=$PWD/x.ot save_on_exit:=true exit_at_end:=true
     rosservice call /octree_builder/save     # any time: writes ~save_path -->
<launch>
  <arg name="bag" doc="bag to play (absolute path)"/>
  <arg name="rate" default="1.0" doc="playback speed factor (rosbag play -r); the builder keeps up with 1.0 at QVGA/VGA"/>
  <arg name="exit_at_end" default="false" doc="shut everything down when the bag ends (with save_on_exit: a one-shot bag to file)"/>
  <arg name="loop" default="false" doc="replay the bag forever (rosbag play --loop), e.g. for a soak run"/>
  <arg name="start_delay_s" default="2.0" doc="wait before playing [s] (rosbag play --delay), so the builder is up and subscribed"/>
  <arg name="config" default="$(dirname)/../config/builder.yaml" doc="builder parameters (every one commented there); the args below override some"/>
  <arg name="resolution" default="0.05" doc="leaf size [m]"/>
  <arg name="fixed_frame" default="world" doc="REP 105 fixed frame the map is built in, the builder's ~frame_id (map on a mobile robot, world for a fixed arm)"/>
  <arg name="searchable_space_file" default="" doc="searchable-space YAML (frame_id, min, max [m]): only this box is built; empty = everything"/>
  <arg name="save_path" default="$(env PWD)/octree.ot" doc="file for ~save and save_on_exit: .ot (full) or .bt (binary)"/>
  <arg name="save_on_exit" default="false" doc="write save_path when the launch ends"/>
  <arg name="cloud" default="/camera/depth_registered/points" doc="PointCloud2 topic to integrate (playback.launch's output)"/>
  <arg name="rviz" default="false" doc="start RViz with config/octree.rviz"/>

  <!-- XYZ clouds are enough for the octree (rgb:=false skips the RGB synchroniser) -->
  <include file="$(dirname)/playback.launch">
    <arg name="bag" value="$(arg bag)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="exit_at_end" value="$(arg exit_at_end)"/>
    <arg name="loop" value="$(arg loop)"/>
    <arg name="start_delay_s" value="$(arg start_delay_s)"/>
    <arg name="rgb" value="false"/>
  </include>

  <node pkg="spatial_change_detection" type="octree_builder_node" name="octree_builder" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="resolution" value="$(arg resolution)"/>
    <param name="frame_id" value="$(arg fixed_frame)"/>
    <param name="searchable_space_file" value="$(arg searchable_space_file)"/>
    <param name="save_path" value="$(arg save_path)"/>
    <param name="save_on_shutdown" value="$(arg save_on_exit)"/>
    <remap from="cloud_in" to="$(arg cloud)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="octree_rviz" args="-d $(dirname)/../config/octree.rviz"/>
</launch>
