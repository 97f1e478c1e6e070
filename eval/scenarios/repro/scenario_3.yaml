# Reproduction scenario 3 of the dissertation's test bench (SPEC section 7, Table 7).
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
  - id: box_a
    type: small_box
    model: "BNA20"   # 600 x 400 x 200 mm, turned: 0.4 m along the rack
    on_rack: {rack: rack_r1, level: 0, x_m: -0.9, y_m: -0.25, yaw_deg: 90}
  - id: box_d
    type: small_box
    model: "06432_small"   # 396 x 297 x 213 mm
    on_rack: {rack: rack_r1, level: 0, x_m: 0.9, y_m: -0.4015, yaw_deg: 0}
  - id: box_f
    type: small_box
    model: "ANC20"   # 400 x 300 x 200 mm
    on_rack: {rack: rack_r1, level: 1, x_m: -0.3, y_m: -0.4, yaw_deg: 0}
  - id: box_g
    type: small_box
    model: "BNA20"   # 600 x 400 x 200 mm, turned
    on_rack: {rack: rack_r1, level: 1, x_m: 0.3, y_m: -0.25, yaw_deg: 90}
