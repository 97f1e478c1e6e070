# phase2_click_camera_points parameters (private, ~name). Subscribes to clicked_point.
world_frame: world
ee_frame: ee_link                # arm frame whose pose is stored with each click
camera_frame: camera_link        # clicks are transformed into this frame
tool_points_file: calibration_tool_points.yaml   # phase 1 output: how many points to expect
num_points: 3                    # expected points when tool_points_file is missing
min_point_distance_m: 0.05       # [m]
min_line_distance_m: 0.02        # [m]
output_file: calibration_camera_points.yaml
tf_timeout_s: 1.0                # [s]
