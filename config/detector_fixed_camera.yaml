# Profile "fixed-camera": both recordings come from one static camera pose (a tabletop rig, a
# fixed arm's camera at a stored pose), so surfaces do not move between them and every shifted
# surface is a change. Load after config/detector.yaml (launch/detect.launch profile:=fixed-camera);
# the same as `detect --profile fixed-camera`. Measured in eval/README.md ("Profiles").
tolerance_m: 0.0
# The camera's position in the fixed frame [m]: a change then needs the recording that calls the
# space free to have had a line of sight to it (free space behind an object is only grazed).
# viewpoints_m: [[0.0, 0.0, 0.0]]
