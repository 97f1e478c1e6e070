<?xml version="1.0"?>
<!-- Play back an OpenNI2-layout recording (record.launch, or scenario_sim's make_scenario) on
     simulated time and turn its registered depth + RGB into a point cloud, as openni2_launch
     would: /camera/depth_registered/points (sensor_msgs/PointCloud2, XYZRGB, organised, in
     camera_rgb_optical_frame). Needs Debian's libdepth-image-proc (depth_image_proc nodelets).

     roslaunch launch/playback.launch bag:=$PWD/x.bag [rate:=0.5] [loop:=true]

     Rectification: the Xtion/Kinect register depth to RGB in hardware and report no lens
     distortion, so image_raw is used as image_rect (no image_proc step). -->
<launch>
  <arg name="bag" doc="bag to play (absolute path, or relative to ROS_HOME)"/>
  <arg name="rate" default="1.0" doc="playback speed factor (rosbag play -r)"/>
  <arg name="start_delay_s" default="2.0"
       doc="wait before playing [s], so the nodelets are up and subscribed"/>
  <arg name="loop" default="false" doc="replay the bag forever"/>
  <arg name="exit_at_end" default="false" doc="shut the whole launch down when the bag ends"/>
  <arg name="camera" default="camera" doc="camera namespace of the recorded topics"/>
  <arg name="rgb" default="true"
       doc="true: XYZRGB cloud from depth + RGB; false: XYZ cloud from depth only"/>
  <arg name="queue_size" default="10" doc="depth/RGB synchroniser queue of the nodelet"/>

  <param name="use_sim_time" value="true"/>

  <arg name="loop_flag" value="$(eval '--loop' if loop else '')" doc="internal: rosbag play's --loop from loop (not settable)"/>
  <node pkg="rosbag" type="play" name="player" output="screen" required="$(arg exit_at_end)"
        args="--clock -d $(arg start_delay_s) -r $(arg rate) $(arg loop_flag) $(arg bag)"/>

  <group ns="$(arg camera)">
    <node pkg="nodelet" type="nodelet" name="$(arg camera)_nodelet_manager" args="manager"
          output="screen"/>

    <!-- depth_registered/image_raw + rgb/image_raw -> depth_registered/points (XYZRGB) -->
    <node if="$(arg rgb)" pkg="nodelet" type="nodelet" name="points_xyzrgb_hw_registered"
          args="load depth_image_proc/point_cloud_xyzrgb $(arg camera)_nodelet_manager">
      <remap from="rgb/image_rect_color" to="rgb/image_raw"/>
      <remap from="depth_registered/image_rect" to="depth_registered/image_raw"/>
      <param name="queue_size" value="$(arg queue_size)"/>
    </node>

    <!-- depth_registered/image_raw -> depth_registered/points (XYZ only) -->
    <node unless="$(arg rgb)" pkg="nodelet" type="nodelet" name="points_xyz_registered"
          args="load depth_image_proc/point_cloud_xyz $(arg camera)_nodelet_manager">
      <remap from="camera_info" to="depth_registered/camera_info"/>
      <remap from="image_rect" to="depth_registered/image_raw"/>
      <remap from="points" to="depth_registered/points"/>
      <param name="queue_size" value="$(arg queue_size)"/>
    </node>
  </group>
</launch>
