<?xml version="1.0"?>
<!-- Three-phase calibration of the arm-mounted camera: ee_link -> camera_link (SPEC §4).
     Run the phases one after the other; the arm driver (tf world -> ... -> ee_link) must run.

     roslaunch launch/calibrate.launch phase:=1   # touch 3 plane points with the tool tip; Enter
                                                  # (or rosservice call /phase1/record) at each
     roslaunch launch/calibrate.launch phase:=2   # camera on; RViz "Publish Point" on the same 3
     roslaunch launch/calibrate.launch phase:=3   # solve, write calibration_file, publish it
     roslaunch launch/calibrate.launch phase:=publish   # later runs: publish the stored result
     Phase 2 needs the camera cloud on /camera/depth_registered/points (driver, or playback). -->
<launch>
  <arg name="phase" default="1" doc="1 | 2 | 3 | publish"/>
  <arg name="tool_points_file" default="$(dirname)/../config/calibration_tool_points.yaml"
       doc="phase 1 output (world frame)"/>
  <arg name="camera_points_file" default="$(dirname)/../config/calibration_camera_points.yaml"
       doc="phase 2 output (camera frame + arm pose per click)"/>
  <arg name="calibration_file" default="$(dirname)/../config/calibration.yaml"
       doc="phase 3 output, published as ee_frame -> camera_frame on /tf_static"/>
  <arg name="world_frame" default="world" doc="REP 105 fixed frame of the arm base and the tool points (world for a fixed arm, map on a mobile robot)"/>
  <arg name="ee_frame" default="ee_link" doc="parent of the calibrated transform"/>
  <arg name="camera_frame" default="camera_link" doc="child of the calibrated transform"/>
  <arg name="tip_frame" default="ee_link" doc="frame of the tool that touches the points"/>
  <arg name="tip_offset_m" default="[0.0, 0.0, 0.0]" doc="tool tip in tip_frame [m]"/>
  <arg name="num_points" default="3" doc="points to touch / click (>= 3; more averages noise)"/>
  <arg name="launch_prefix" default="" doc="e.g. 'xterm -e' to give phase 1 its own console for Enter"/>
  <arg name="rviz" default="true" doc="phase 2: start RViz on the camera cloud"/>

  <node if="$(eval str(phase) == '1')" pkg="camera_calibration_3pt" type="phase1_record_tool_points"
        name="phase1" output="screen" launch-prefix="$(arg launch_prefix)">
    <rosparam command="load" file="$(find camera_calibration_3pt)/config/phase1.yaml"/>
    <param name="world_frame" value="$(arg world_frame)"/>
    <param name="tip_frame" value="$(arg tip_frame)"/>
    <rosparam param="tip_offset_m" subst_value="true">$(arg tip_offset_m)</rosparam>
    <param name="num_points" value="$(arg num_points)"/>
    <param name="output_file" value="$(arg tool_points_file)"/>
  </node>

  <group if="$(eval str(phase) == '2')">
    <node pkg="camera_calibration_3pt" type="phase2_click_camera_points" name="phase2" output="screen">
      <rosparam command="load" file="$(find camera_calibration_3pt)/config/phase2.yaml"/>
      <param name="world_frame" value="$(arg world_frame)"/>
      <param name="ee_frame" value="$(arg ee_frame)"/>
      <param name="camera_frame" value="$(arg camera_frame)"/>
      <param name="tool_points_file" value="$(arg tool_points_file)"/>
      <param name="num_points" value="$(arg num_points)"/>
      <param name="output_file" value="$(arg camera_points_file)"/>
    </node>
    <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../config/calibration_tool.rviz"/>
  </group>

  <node if="$(eval str(phase) == '3')" pkg="camera_calibration_3pt" type="phase3_solve" name="phase3"
        output="screen" args="--tool-points $(arg tool_points_file) --camera-points $(arg camera_points_file)
                              -o $(arg calibration_file)"/>

  <!-- The static transform publisher: re-reads calibration_file when it changes. -->
  <node if="$(eval str(phase) in ('3', 'publish'))" pkg="camera_calibration_3pt" type="publish_calibration"
        name="publish_calibration" output="screen">
    <param name="calibration_file" value="$(arg calibration_file)"/>
  </node>
</launch>
