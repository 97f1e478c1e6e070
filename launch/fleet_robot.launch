<?xml version="1.0"?>
<!-- One robot of launch/fleet.launch: in namespace /ROBOT, its depth -> cloud nodelet, its own
     octree_builder (-> /ROBOT/octomap_full) and detector (-> /ROBOT/detector/inconsistencies, which
     the fleet's one wm_json_bridge subscribes). The robot's camera topics are /ROBOT/camera/...
     and its tf frames ROBOT/camera_link, ROBOT/camera_rgb_optical_frame, ... (a tf prefix: one tf
     tree under one master needs unique frame names; world is shared). A real OpenNI2 camera gets
     them from openni2_launch with camera:=camera tf_prefix:=ROBOT inside <group ns="ROBOT">;
     make_scenario - -robot ROBOT writes bags that way.
     Normally included by fleet.launch; alone: roslaunch launch/fleet_robot.launch robot:=robot_1 -->
<launch>
  <arg name="robot" doc="robot id = namespace (robot_1 ... robot_5); its frames are ROBOT/camera_* (tf prefix)"/>
  <arg name="machine" default="" doc="roslaunch machine name (a machine tag of fleet.launch's machines file) this robot's nodes run on; empty = this machine"/>
  <arg name="depth_to_cloud" default="true" doc="true: make camera/depth_registered/points from camera/depth_registered/image_raw (depth_image_proc, as playback.launch); false: the camera driver publishes the cloud"/>
  <arg name="resolution" default="0.05" doc="leaf size of the robot's map [m] (the model octree's)"/>
  <arg name="fixed_frame" default="world" doc="REP 105 fixed frame shared by the fleet (map for mobile robots)"/>
  <arg name="model_topic" default="/model_octomap" doc="model octree topic every robot's detector compares with"/>
  <arg name="builder_config" default="$(dirname)/../config/builder.yaml" doc="builder parameters (commented there)"/>
  <arg name="detector_config" default="$(dirname)/../config/detector.yaml" doc="detector parameters (commented there)"/>

  <group ns="$(arg robot)">
    <group ns="camera" if="$(arg depth_to_cloud)">
      <node machine="$(arg machine)" pkg="nodelet" type="nodelet" name="camera_nodelet_manager" args="manager" output="screen"/>
      <node machine="$(arg machine)" pkg="nodelet" type="nodelet" name="points_xyz_registered"
            args="load depth_image_proc/point_cloud_xyz camera_nodelet_manager">
        <remap from="camera_info" to="depth_registered/camera_info"/>
        <remap from="image_rect" to="depth_registered/image_raw"/>
        <remap from="points" to="depth_registered/points"/>
      </node>
    </group>

    <node machine="$(arg machine)" pkg="spatial_change_detection" type="octree_builder_node" name="octree_builder" output="screen">
      <rosparam command="load" file="$(arg builder_config)"/>
      <param name="resolution" value="$(arg resolution)"/>
      <param name="frame_id" value="$(arg fixed_frame)"/>
      <param name="save_path" value="$(env HOME)/.ros/$(arg robot)_octree.ot"/>
      <remap from="cloud_in" to="camera/depth_registered/points"/>
    </node>

    <node machine="$(arg machine)" pkg="spatial_change_detection" type="detector_node" name="detector" output="screen">
      <rosparam command="load" file="$(arg detector_config)"/>
      <param name="fixed_frame" value="$(arg fixed_frame)"/>
      <param name="camera_frame" value="$(arg robot)/camera_rgb_optical_frame"/>
      <remap from="model_octomap" to="$(arg model_topic)"/>
      <remap from="target_octomap" to="octomap_full"/>
    </node>
  </group>
</launch>
