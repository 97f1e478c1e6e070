<?xml version="1.0"?>
<!-- A fleet under one master (issue 11): robots /robot_1 ... /robot_N (N = robots, 1..5), each with
     its own camera frames (robot_k/camera_link ...), depth -> cloud, octree_builder and detector
     (launch/fleet_robot.launch), all compared with one model octree, and ONE wm_json_bridge that
     merges every robot's inconsistencies into one journal (the same change seen by several robots
     is one update naming all sources: src/wm_json_bridge/README.md, "Fleet").

     Simulated fleet (bags from make_scenario - -robot robot_k, played by one rosbag play - -clock):
       roslaunch launch/fleet.launch robots:=3 model_file:=$PWD/before.ot bags:="$PWD/r1.bag $PWD/r2.bag $PWD/r3.bag"
     Live robots (camera drivers publish /robot_k/camera/...):
       roslaunch launch/fleet.launch robots:=2 model_file:=$PWD/before.ot
     Then: rosrun wm_json_bridge wm_journal ~/.ros/wm_json_bridge/fleet.jsonl

     roslaunch cannot loop, so there is one include per robot below, up to 5; for more, copy the
     last include with the next number (and raise the check of robots_checked).

     Several machines, with ROS's own multi-machine setup (no engine of ours): one master, e.g. on
     the server "wm-server"; on every machine ROS_MASTER_URI=http://wm-server:11311 and ROS_IP (or
     ROS_HOSTNAME) = that machine's own address reachable from all others (each node advertises it;
     a wrong one gives topics that connect but never deliver). machines:=FILE names a launch file
     with <machine> tags named robot_1 ... robot_N (address, user, env-loader: a script on that
     machine that sources its workspace, e.g. /opt/ws/env.sh); each robot's nodes then start on its
     own machine over ssh (roslaunch needs key login and the host in known_hosts), while the model
     publisher, the bag player and the bridge stay where roslaunch runs. Example machines file:
       <launch>
         <machine name="robot_1" address="192.168.1.21" user="robot" env-loader="/opt/ws/env.sh"/>
         <machine name="robot_2" address="192.168.1.22" user="robot" env-loader="/opt/ws/env.sh"/>
       </launch>
     Clocks: stamps from several machines are compared (tf, the bridge's ordering), so run chrony
     or ntp on all of them. -->
<launch>
  <arg name="robots" default="3" doc="number of robots, 1..5: namespaces /robot_1 ... /robot_N"/>
  <arg name="model_file" doc="model octree (.ot/.bt) every detector compares with, published latched on /model_octomap"/>
  <arg name="bags" default="" doc="simulated fleet: space-separated absolute paths of bags made with make_scenario --robot robot_k, played together by one rosbag play --clock; empty = live cameras"/>
  <arg name="rate" default="1.0" doc="bag playback speed factor (rosbag play -r)"/>
  <arg name="start_delay_s" default="3.0" doc="wait before playing the bags [s], so every node is up and subscribed"/>
  <arg name="exit_at_end" default="false" doc="shut everything down when the bags end"/>
  <arg name="machines" default="" doc="launch file with machine tags named robot_1 ... robot_N; each robot's nodes run on its machine (see the comment at the top); empty = all here"/>
  <arg name="world_model" default="$(dirname)/../config/world_model_example.json" doc="World Model JSON the updates are attributed to"/>
  <arg name="journal" default="$(env HOME)/.ros/wm_json_bridge/fleet.jsonl" doc="the fleet's one journal of update documents (JSON Lines; the sequence continues across restarts)"/>
  <arg name="report_min_cycles" default="3" doc="a robot's inconsistency is reported once seen in this many of that robot's consecutive detector cycles"/>
  <arg name="resolution" default="0.05" doc="leaf size of every robot's map [m] (the model octree's)"/>
  <arg name="fixed_frame" default="world" doc="REP 105 fixed frame shared by the fleet (map for mobile robots)"/>
  <arg name="depth_to_cloud" default="true" doc="true: each robot makes its cloud from depth_registered/image_raw (depth_image_proc); false: its camera driver publishes camera/depth_registered/points"/>
  <arg name="builder_config" default="$(dirname)/../config/builder.yaml" doc="builder parameters of every robot (commented there)"/>
  <arg name="detector_config" default="$(dirname)/../config/detector.yaml" doc="detector parameters of every robot (commented there)"/>
  <arg name="bridge_config" default="$(find wm_json_bridge)/config/wm_bridge.yaml" doc="all other bridge parameters, commented"/>

  <!-- An unknown name is roslaunch's only way to stop with a message: it names the limit. -->
  <arg name="robots_checked" value="$(eval robots if 1 &lt;= robots &lt;= 5 else fleet_launch_robots_must_be_1_to_5)" doc="internal: robots, checked (not settable)"/>
  <arg name="robot_ids" value="$(eval '[' + ', '.join('robot_%d' % k for k in range(1, robots_checked + 1)) + ']')" doc="internal: the robot ids (not settable)"/>

  <include if="$(eval machines != '')" file="$(arg machines)"/>
  <arg name="on_machine" value="$(eval machines != '')" doc="internal: run each robot on its machine (not settable)"/>

  <param if="$(eval bags != '')" name="use_sim_time" value="true"/>
  <node if="$(eval bags != '')" pkg="rosbag" type="play" name="fleet_player" output="screen" required="$(arg exit_at_end)"
        args="--clock -d $(arg start_delay_s) -r $(arg rate) $(arg bags)"/>

  <node pkg="octomap_file_tools" type="file2octomap_msg" name="model_publisher"
        args="$(arg model_file) --frame-id $(arg fixed_frame)" output="screen">
    <remap from="octomap" to="/model_octomap"/>
  </node>

  <include if="$(eval robots_checked >= 1)" file="$(dirname)/fleet_robot.launch">
    <arg name="robot" value="robot_1"/>
    <arg name="machine" value="$(eval 'robot_1' if on_machine else '')"/>
    <arg name="depth_to_cloud" value="$(arg depth_to_cloud)"/>
    <arg name="resolution" value="$(arg resolution)"/>
    <arg name="fixed_frame" value="$(arg fixed_frame)"/>
    <arg name="builder_config" value="$(arg builder_config)"/>
    <arg name="detector_config" value="$(arg detector_config)"/>
  </include>
  <include if="$(eval robots_checked >= 2)" file="$(dirname)/fleet_robot.launch">
    <arg name="robot" value="robot_2"/>
    <arg name="machine" value="$(eval 'robot_2' if on_machine else '')"/>
    <arg name="depth_to_cloud" value="$(arg depth_to_cloud)"/>
    <arg name="resolution" value="$(arg resolution)"/>
    <arg name="fixed_frame" value="$(arg fixed_frame)"/>
    <arg name="builder_config" value="$(arg builder_config)"/>
    <arg name="detector_config" value="$(arg detector_config)"/>
  </include>
  <include if="$(eval robots_checked >= 3)" file="$(dirname)/fleet_robot.launch">
    <arg name="robot" value="robot_3"/>
    <arg name="machine" value="$(eval 'robot_3' if on_machine else '')"/>
    <arg name="depth_to_cloud" value="$(arg depth_to_cloud)"/>
    <arg name="resolution" value="$(arg resolution)"/>
    <arg name="fixed_frame" value="$(arg fixed_frame)"/>
    <arg name="builder_config" value="$(arg builder_config)"/>
    <arg name="detector_config" value="$(arg detector_config)"/>
  </include>
  <include if="$(eval robots_checked >= 4)" file="$(dirname)/fleet_robot.launch">
    <arg name="robot" value="robot_4"/>
    <arg name="machine" value="$(eval 'robot_4' if on_machine else '')"/>
    <arg name="depth_to_cloud" value="$(arg depth_to_cloud)"/>
    <arg name="resolution" value="$(arg resolution)"/>
    <arg name="fixed_frame" value="$(arg fixed_frame)"/>
    <arg name="builder_config" value="$(arg builder_config)"/>
    <arg name="detector_config" value="$(arg detector_config)"/>
  </include>
  <include if="$(eval robots_checked >= 5)" file="$(dirname)/fleet_robot.launch">
    <arg name="robot" value="robot_5"/>
    <arg name="machine" value="$(eval 'robot_5' if on_machine else '')"/>
    <arg name="depth_to_cloud" value="$(arg depth_to_cloud)"/>
    <arg name="resolution" value="$(arg resolution)"/>
    <arg name="fixed_frame" value="$(arg fixed_frame)"/>
    <arg name="builder_config" value="$(arg builder_config)"/>
    <arg name="detector_config" value="$(arg detector_config)"/>
  </include>

  <node pkg="wm_json_bridge" type="wm_json_bridge_node" name="wm_json_bridge" output="screen">
    <rosparam command="load" file="$(arg bridge_config)"/>
    <param name="model_path" type="str" value="$(arg world_model)"/>
    <param name="journal_path" type="str" value="$(arg journal)"/>
    <param name="report_min_cycles" type="int" value="$(arg report_min_cycles)"/>
    <rosparam param="robots" subst_value="true">$(arg robot_ids)</rosparam>
    <param name="robot_topic" type="str" value="/{robot}/detector/inconsistencies"/>
  </node>
</launch>
