<?xml version="1.0"?>
<!-- The fixed frames of an OpenNI2 camera, as openni2_launch publishes them (and scenario_sim
     simulates): camera_link -> camera_{rgb,depth}_frame -> camera_{rgb,depth}_optical_frame, on
     /tf_static by tf2_ros's static_transform_publisher (Debian: tf2-tools).
     Included by launch/record.launch; roslaunch openni2_camera_lite camera_frames.launch -->
<launch>
  <arg name="camera" default="camera" doc="frame prefix: CAMERA_link, CAMERA_rgb_optical_frame, ..."/>
  <arg name="rgb_y_m" default="-0.045" doc="y of the RGB camera in CAMERA_link [m] (Xtion / Kinect)"/>
  <arg name="depth_y_m" default="-0.02" doc="y of the depth (IR) camera in CAMERA_link [m]"/>
  <!-- x forward / z up -> z forward / x right / y down (REP 103 optical): quaternion x y z w. -->
  <arg name="optical" value="-0.5 0.5 -0.5 0.5"/>

  <node pkg="tf2_ros" type="static_transform_publisher" name="$(arg camera)_link_to_rgb"
        args="0 $(arg rgb_y_m) 0 0 0 0 1 $(arg camera)_link $(arg camera)_rgb_frame"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="$(arg camera)_link_to_depth"
        args="0 $(arg depth_y_m) 0 0 0 0 1 $(arg camera)_link $(arg camera)_depth_frame"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="$(arg camera)_rgb_to_optical"
        args="0 0 0 $(arg optical) $(arg camera)_rgb_frame $(arg camera)_rgb_optical_frame"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="$(arg camera)_depth_to_optical"
        args="0 0 0 $(arg optical) $(arg camera)_depth_frame $(arg camera)_depth_optical_frame"/>
</launch>
