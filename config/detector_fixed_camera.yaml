# Profile "fixed-camera": both recordings come from one static camera pose (a tabletop rig, a
# fixed arm's camera at a stored pose), so surfaces do not move between them and every shifted
# surface is a change. Load after config/detector.yaml (launch/detect.launch profile:=fixed-camera);
# the same as `detect --profile fixed-camera`. Measured in eval/README.md ("Profiles").
tolerance_m: 0.0
# The camera's position in the fixed frame [m]: a change then needs the recording that calls the
# space free to have had a line of sight to it (free space behind an object is only grazed).
# viewpoints_m: [[0.0, 0.0, 0.0]]
# One fixed camera's model may be a single view: each free leaf then holds one miss (p 0.40), never
# "firmly" free, and the firm-free test (detector.yaml) would drop every exceeding cluster. Space
# the camera only grazed is what the line-of-sight test (viewpoints_m) handles for a fixed camera.
exceeding_firm_free_min_fraction: 0.0
# A new object hides the surfaces behind it from the one camera (the table in its shadow is then
# occupied in the model and unknown in the target): the extent growth would follow that table.
extent_growth_max_m: 0.0
# Instead the cells continue a short way over surface the other capture has no evidence for: the
# band the builder leaves unknown in front of each surface (its 4 cm carve stop + half a voxel),
# such as a new box's top where the old box stood (eval/README.md, "Profiles").
unseen_growth_m: 0.05
