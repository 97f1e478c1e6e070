<?xml version="1.0"?>
<!-- Define the detector's model in RViz: free/occupied regions (region_tool) and/or the searchable
     box (searchable_space_tool), over a backdrop cloud merged from a bag (merge_clouds).

     roslaunch launch/region_definition.launch bag:=$PWD/sweep.bag            # merge + regions
     roslaunch launch/region_definition.launch backdrop_pcd:=$PWD/merged.pcd tool:=searchable
     Regions go to ROS params under regions_namespace at every edit (a running detector in
     regions mode follows them); right-click a box for the menu (free / occupied, add, duplicate,
     delete, save, load). Save writes regions_file / searchable_file. -->
<launch>
  <arg name="tool" default="regions" doc="regions | searchable | both"/>
  <arg name="frame_id" default="world" doc="frame of regions, box and backdrop"/>
  <arg name="regions_file" default="$(dirname)/../config/regions.yaml"
       doc="regions YAML loaded at start if regions_namespace is empty, and written by Save"/>
  <arg name="regions_namespace" default="/regions" doc="param namespace the detector reads"/>
  <arg name="searchable_file" default="$(dirname)/../config/searchable_space.yaml"
       doc="searchable-space YAML loaded at start if it exists, and written by Save"/>
  <arg name="bag" default="" doc="bag whose clouds / depth images become the backdrop ('' = none)"/>
  <arg name="backdrop_pcd" default="" doc="publish this PCD as the backdrop instead of merging a bag"/>
  <arg name="merged_pcd" default="merged_backdrop.pcd"
       doc="where merge_clouds writes the merged cloud (relative paths: ROS_HOME, ~/.ros)"/>
  <arg name="voxel_size_m" default="0.02" doc="voxel filter of the merged cloud [m]"/>
  <arg name="rviz" default="true" doc="start RViz with the tool's config"/>

  <node if="$(eval tool in ('regions', 'both'))" pkg="region_definition_tool" type="region_tool"
        name="region_tool" output="screen">
    <rosparam command="load" file="$(find region_definition_tool)/config/region_tool.yaml"/>
    <param name="frame_id" value="$(arg frame_id)"/>
    <param name="file" value="$(arg regions_file)"/>
    <param name="regions_namespace" value="$(arg regions_namespace)"/>
  </node>

  <node if="$(eval tool in ('searchable', 'both'))" pkg="region_definition_tool"
        type="searchable_space_tool" name="searchable_space_tool" output="screen">
    <rosparam command="load" file="$(find region_definition_tool)/config/searchable_space_tool.yaml"/>
    <param name="frame_id" value="$(arg frame_id)"/>
    <param name="file" value="$(arg searchable_file)"/>
  </node>

  <!-- Backdrop: latched on /merged_cloud. -->
  <node if="$(eval bag != '')" pkg="region_definition_tool" type="merge_clouds" name="merge_clouds"
        output="screen" args="$(arg bag) -o $(arg merged_pcd) --voxel-size-m $(arg voxel_size_m)
                              --target-frame $(arg frame_id) --topic /merged_cloud"/>
  <node if="$(eval bag == '' and backdrop_pcd != '')" pkg="region_definition_tool" type="merge_clouds"
        name="merge_clouds" output="screen"
        args="--pcd $(arg backdrop_pcd) --target-frame $(arg frame_id) --topic /merged_cloud"/>

  <arg name="rviz_config" value="$(eval 'searchable_space_tool' if tool == 'searchable' else 'region_tool')"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../config/$(arg rviz_config).rviz"/>
</launch>
