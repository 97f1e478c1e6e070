# Reproduction scenario 4 of the dissertation's test bench (SPEC section 7, Table 7).
# Eight box slots (a..h) on one 2.4 m gravity rack; every scenario holds a subset:
#   S1 = {a, b, c}, S2 = {a, b, d, e}, S3 = {a, d, f, g}, S4 = {} (empty rack), S5 = {f, g, h}.
# Why these subsets, and where they cannot match Table 7: eval/README.md.
# Format: src/scenario_sim/README.md. Lengths [m], angles [deg].
frame_id: world
objects:
  - id: rack_r1
    type: rack
    pose: {position: [0.013, 0.021, 0.0], rpy_deg: [0, 0, 0]}   # off the voxel grid, see README
    rack: {length_m: 2.4, depth_m: 1.2, height_m: 2.0, level_heights_m: [0.362, 0.862],
           slope_height_m: 1.45, slope_angle_deg: 8.0}
  # scenario 4: no boxes at all
