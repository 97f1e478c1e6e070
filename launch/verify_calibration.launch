<?xml version="1.0"?>
<!-- Verify a calibration: the stored ee_link -> camera_link, the arm's tf, the camera cloud, and
     RViz accumulating clouds (decay time 30 s, config/verify_calibration.rviz). Move the arm:
     a good calibration leaves no ghost trail.

     roslaunch launch/verify_calibration.launch                   # live camera + arm already running
     roslaunch launch/verify_calibration.launch bag:=$PWD/sweep.bag
     With a bag, its own transform to camera_frame (the recording's calibration) is dropped by
     tf_filter_relay, so only the stored calibration places the camera. -->
<launch>
  <arg name="bag" default="" doc="recording to play ('' = live camera and arm)"/>
  <arg name="rate" default="1.0" doc="bag playback speed factor"/>
  <arg name="calibration_file" default="$(dirname)/../config/calibration.yaml"
       doc="phase 3 output to verify"/>
  <arg name="camera_frame" default="camera_link" doc="child frame of the calibration"/>
  <arg name="camera" default="camera" doc="camera namespace"/>
  <arg name="make_cloud" default="true"
       doc="turn camera/depth_registered/image_raw into camera/depth_registered/points here"/>
  <arg name="rviz" default="true" doc="start RViz with config/verify_calibration.rviz"/>

  <node pkg="camera_calibration_3pt" type="publish_calibration" name="publish_calibration" output="screen">
    <param name="calibration_file" value="$(arg calibration_file)"/>
  </node>

  <group if="$(eval bag != '')">
    <param name="use_sim_time" value="true"/>
    <node pkg="rosbag" type="play" name="player" output="screen"
          args="--clock -d 2 --loop -r $(arg rate) $(arg bag) /tf:=/bag/tf /tf_static:=/bag/tf_static"/>
    <node pkg="camera_calibration_3pt" type="tf_filter_relay" name="tf_filter_relay" output="screen">
      <remap from="tf_in" to="/bag/tf"/>
      <remap from="tf_static_in" to="/bag/tf_static"/>
      <rosparam param="drop_child_frames" subst_value="true">[$(arg camera_frame)]</rosparam>
    </node>
  </group>

  <node if="$(arg make_cloud)" ns="$(arg camera)" pkg="nodelet" type="nodelet" name="verify_points_xyz"
        args="standalone depth_image_proc/point_cloud_xyz">
    <remap from="camera_info" to="depth_registered/camera_info"/>
    <remap from="image_rect" to="depth_registered/image_raw"/>
    <remap from="points" to="depth_registered/points"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../config/verify_calibration.rviz"/>
</launch>
