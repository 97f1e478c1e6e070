# Example regions for the detector's mode 2 (shared format; lengths in metres, world frame).
# Load with: rosparam load config/regions_example.yaml /regions
# Edit in RViz with: roslaunch launch/region_definition.launch regions_file:=$(pwd)/config/regions_example.yaml
frame_id: world
regions:
  rack_r1_level_0:
    name: "rack R1 level 0, box slot"
    center: [0.0, 0.0, 0.465]
    size: [0.6, 0.4, 0.2]
    state: occupied
  rack_r1_level_1:
    name: "rack R1 level 1, empty slot"
    center: [0.0, 0.0, 0.965]
    size: [0.6, 0.4, 0.2]
    state: free
