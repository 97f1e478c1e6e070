<?xml version="1.0"?>
<!-- Record an RGB-D session (dissertation §4.3.5): our OpenNI2 driver (openni2_camera_lite,
     hardware depth registration on) plus rosbag record of raw RGB, registered depth, their
     camera_info and tf. With no camera attached the driver exits with a clear message and,
     being required, takes the whole launch down.

     roslaunch launch/record.launch bag:=$HOME/bags/rack1 [resolution:=qvga]

     The robot's tf (world -> ... -> ee_link) and ee_link -> camera_link (calibrate.launch) must
     come from elsewhere; this file only adds camera_link -> optical frames, as openni2_launch. -->
<launch>
  <arg name="bag" default="$(env HOME)/openni2_recording"
       doc="bag name prefix (rosbag record -o; a date stamp is appended)"/>
  <arg name="camera" default="camera" doc="camera namespace and frame prefix"/>
  <arg name="device_uri" default="" doc="OpenNI2 device URI; empty = first device"/>
  <arg name="resolution" default="vga" doc="vga (640x480) or qvga (320x240)"/>
  <arg name="fps_hz" default="30" doc="frame rate [Hz]"/>
  <arg name="publish_tf" default="true"
       doc="publish camera_link -> camera_{rgb,depth}_optical_frame (static)"/>
  <arg name="camera_info_url" default=""
       doc="RGB calibration (file:///path.yaml); empty = ~/.ros/camera_info/openni2_rgb.yaml if it exists, else the device's intrinsics"/>
  <arg name="extra_topics" default="" doc="more topics to record, space separated"/>

  <arg name="width_px" value="$(eval 640 if resolution == 'vga' else 320)"/>
  <arg name="height_px" value="$(eval 480 if resolution == 'vga' else 240)"/>

  <group ns="$(arg camera)">
    <node pkg="openni2_camera_lite" type="openni2_camera_lite_node" name="driver"
          output="screen" required="true">
      <param name="device_uri" value="$(arg device_uri)"/>
      <param name="width_px" value="$(arg width_px)"/>
      <param name="height_px" value="$(arg height_px)"/>
      <param name="fps_hz" value="$(arg fps_hz)"/>
      <param name="depth_registration" value="true"/>
      <param name="color_enabled" value="true"/>
      <param name="rgb_frame_id" value="$(arg camera)_rgb_optical_frame"/>
      <param name="depth_frame_id" value="$(arg camera)_depth_optical_frame"/>
      <param name="camera_info_url" value="$(arg camera_info_url)"/>
    </node>
  </group>

  <!-- Same fixed camera frames as openni2_launch and scenario_sim (tf2_ros static publishers). -->
  <include if="$(arg publish_tf)" file="$(find openni2_camera_lite)/launch/camera_frames.launch">
    <arg name="camera" value="$(arg camera)"/>
  </include>

  <!-- rosbag record, started only once the driver advertises depth (no empty bags). -->
  <node pkg="openni2_camera_lite" type="record_when_ready" name="recorder" output="screen"
        args="--wait-for /$(arg camera)/depth_registered/image_raw -- -o $(arg bag)
              /$(arg camera)/rgb/image_raw /$(arg camera)/rgb/camera_info
              /$(arg camera)/depth_registered/image_raw /$(arg camera)/depth_registered/camera_info
              /tf /tf_static $(arg extra_topics)"/>
</launch>
