# region_tool parameters (private, ~name). Lengths in metres.
frame_id: world               # frame of the region boxes (a loaded file's frame_id wins)
regions_namespace: /regions   # param namespace written at every edit; the detector reads it
file: regions.yaml            # default save/load path (relative: the node's cwd, ROS_HOME)
file_dir: ""                  # ~save/~load reach only files in this directory; "" = the directory of file
default_size_m: [0.6, 0.4, 0.3]   # size of a region made with "Add region" [m]
tool_position_m: [0.0, 0.0, 1.0]  # where the always-present "region tool" menu handle sits [m]
min_size_m: 0.01              # the corner handle cannot shrink an edge below this [m]
handle_scale_m: 0.3           # arrow length of the move / scale handles [m]
