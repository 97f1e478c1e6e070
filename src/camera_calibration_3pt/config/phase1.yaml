# phase1_record_tool_points parameters (private, ~name).
world_frame: world
tip_frame: ee_link               # frame of the tool that touches the points
tip_offset_m: [0.0, 0.0, 0.0]    # tool tip position in tip_frame [m]
num_points: 3                    # points to record (>= 3)
min_point_distance_m: 0.05       # refuse a point closer than this to a recorded one [m]
min_line_distance_m: 0.02        # refuse sets whose points all lie within this of one line [m]
output_file: calibration_tool_points.yaml
use_keyboard: true               # Enter on the console records a point (if stdin is a terminal)
tf_timeout_s: 1.0                # wait this long for the tip transform [s]
