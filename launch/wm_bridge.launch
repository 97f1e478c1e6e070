<!-- World Model JSON bridge: spatial_change_detection inconsistencies -> JSON World Model update
     documents on world_model_updates (std_msgs/String) and in a durable journal.
     Example: roslaunch launch/wm_bridge.launch model:=$(pwd)/config/world_model_example.json -->
<launch>
  <arg name="model" default="$(dirname)/../config/world_model_example.json" doc="World Model JSON the updates are attributed to (empty = no attribution)"/>
  <arg name="journal" default="$(env HOME)/.ros/wm_json_bridge/updates.jsonl" doc="journal of update documents (JSON Lines); survives restarts, the sequence continues"/>
  <arg name="inconsistencies" default="/detector/inconsistencies" doc="InconsistencyArray topic of the detector (detect.launch: /detector/inconsistencies, latched)"/>
  <arg name="updates" default="world_model_updates" doc="topic the JSON documents are published on (for the Logistic Planner)"/>
  <arg name="robot_id" default="robot_1" doc="source robot named in every document"/>
  <arg name="apply_updates" default="false" doc="write new World Model version files for confirmed updates (next to the journal, models/)"/>
  <arg name="report_min_cycles" default="3" doc="an inconsistency is reported once seen in this many consecutive detector cycles (live: no update for a flicker); 1 for finished maps, which give one cycle"/>
  <arg name="config" default="$(find wm_json_bridge)/config/wm_bridge.yaml" doc="all other bridge parameters, commented"/>

  <node pkg="wm_json_bridge" type="wm_json_bridge_node" name="wm_json_bridge" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="model_path" type="str" value="$(arg model)"/>
    <param name="journal_path" type="str" value="$(arg journal)"/>
    <param name="robot_id" type="str" value="$(arg robot_id)"/>
    <param name="apply_updates" type="bool" value="$(arg apply_updates)"/>
    <param name="report_min_cycles" type="int" value="$(arg report_min_cycles)"/>
    <remap from="inconsistencies" to="$(arg inconsistencies)"/>
    <remap from="world_model_updates" to="$(arg updates)"/>
  </node>
</launch>
