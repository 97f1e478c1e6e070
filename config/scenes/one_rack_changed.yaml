# one_rack.yaml after people worked in the supermarket: the "target" of a model/target pair.
# Changes against one_rack.yaml (what a detector should report):
#   missing:   box_b2 (BNA20 on level 0) taken away
#   moved:     box_b3 (ANC20 on level 1) from x 0.0 to x 0.6   -> missing + exceeding pair
#   exceeding: box_b5 (06432_small) added on level 1 at x -0.6
#   exceeding: obstacle_1 (a 0.5 m cube) left in front of the rack
frame_id: world
objects:
  - id: rack_r1
    type: rack
    pose: {position: [0.0, 0.0, 0.0], rpy_deg: [0, 0, 0]}
    rack:
      length_m: 2.0
      depth_m: 1.2
      height_m: 2.0
      level_heights_m: [0.35, 0.85]
      slope_height_m: 1.45
      slope_angle_deg: 8.0
      post_width_m: 0.06
      shelf_thickness_m: 0.03
  - id: box_b1
    type: small_box
    model: "06432_large"
    on_rack: {rack: rack_r1, level: 0, x_m: -0.6}
  - id: box_b3
    type: small_box
    model: ANC20
    on_rack: {rack: rack_r1, level: 1, x_m: 0.6}
  - id: box_b4
    type: small_box
    model: "06422"
    on_rack: {rack: rack_r1, level: slope, x_m: 0.5}
  - id: box_b5
    type: small_box
    model: "06432_small"
    on_rack: {rack: rack_r1, level: 1, x_m: -0.6}
  - id: pallet_p1
    type: pallet
    model: "00081"
    pose: {position: [2.2, -0.2, 0.0], rpy_deg: [0, 0, 90]}
  - id: person_1
    type: person
    pose: {position: [-1.6, -0.4, 0.0], rpy_deg: [0, 0, 20]}
  - id: obstacle_1
    type: obstacle
    size: [0.5, 0.5, 0.5]
    pose: {position: [0.3, -1.0, 0.0], rpy_deg: [0, 0, 15]}
