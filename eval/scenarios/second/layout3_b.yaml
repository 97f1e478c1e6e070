# Second set, pair layout3 (see layout3_a.yaml): box_2 and box_6 taken away, box_8 added on
# level 1, box_7 moved 0.3 m along level 2 (= missing at the old place + exceeding at the new).
frame_id: world
objects:
  - id: rack_r1
    type: rack
    pose: {position: [0.0, 0.0, 0.0], rpy_deg: [0, 0, 0]}
    rack: {length_m: 3.0, depth_m: 1.2, height_m: 2.2, level_heights_m: [0.3, 0.75, 1.2],
           slope_height_m: 1.7, slope_angle_deg: 8.0}
  - {id: box_1, type: small_box, model: "06432_large", on_rack: {rack: rack_r1, level: 0, x_m: -1.0, y_m: -0.35}}
  - {id: box_3, type: small_box, model: "06422", on_rack: {rack: rack_r1, level: 0, x_m: 1.0, y_m: -0.35}}
  - {id: box_4, type: small_box, model: "BNA20", on_rack: {rack: rack_r1, level: 1, x_m: -0.9, y_m: -0.35}}
  - {id: box_5, type: small_box, model: "ANC20", on_rack: {rack: rack_r1, level: 1, x_m: 0.3, y_m: -0.4}}
  - {id: box_8, type: small_box, model: "06422", on_rack: {rack: rack_r1, level: 1, x_m: 1.1, y_m: -0.35, yaw_deg: 0}}
  - {id: box_7, type: small_box, model: "06432_small", on_rack: {rack: rack_r1, level: 2, x_m: 0.5, y_m: -0.4}}
