# Second set ("nobody tunes on"), pair layout3: a 3.0 m rack with THREE shelf levels and every
# STAMINA small-box model (SPEC section 6). layout3_b: two boxes taken away, one added, one moved
# 0.3 m along the shelf. Format: src/scenario_sim/README.md. Lengths [m], angles [deg].
frame_id: world
objects:
  - id: rack_r1
    type: rack
    pose: {position: [0.0, 0.0, 0.0], rpy_deg: [0, 0, 0]}
    rack: {length_m: 3.0, depth_m: 1.2, height_m: 2.2, level_heights_m: [0.3, 0.75, 1.2],
           slope_height_m: 1.7, slope_angle_deg: 8.0}
  - {id: box_1, type: small_box, model: "06432_large", on_rack: {rack: rack_r1, level: 0, x_m: -1.0, y_m: -0.35}}
  - {id: box_2, type: small_box, model: "06432_small", on_rack: {rack: rack_r1, level: 0, x_m: 0.0, y_m: -0.4}}
  - {id: box_3, type: small_box, model: "06422", on_rack: {rack: rack_r1, level: 0, x_m: 1.0, y_m: -0.35}}
  - {id: box_4, type: small_box, model: "BNA20", on_rack: {rack: rack_r1, level: 1, x_m: -0.9, y_m: -0.35}}
  - {id: box_5, type: small_box, model: "ANC20", on_rack: {rack: rack_r1, level: 1, x_m: 0.3, y_m: -0.4}}
  - {id: box_6, type: small_box, model: "ANC20", on_rack: {rack: rack_r1, level: 2, x_m: -0.6, y_m: -0.4}}
  - {id: box_7, type: small_box, model: "06432_small", on_rack: {rack: rack_r1, level: 2, x_m: 0.8, y_m: -0.4}}
