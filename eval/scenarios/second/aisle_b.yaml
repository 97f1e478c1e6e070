# Second set, aisle pair (see aisle_a.yaml): pallet_1 gone from the floor, box_2 gone, box_5
# added on rack_r2 level 0, a person standing in the aisle 0.6 m in front of rack_r1.
frame_id: world
objects:
  - id: rack_r1
    type: rack
    pose: {position: [-1.05, 0.0, 0.0], rpy_deg: [0, 0, 0]}
  - id: rack_r2
    type: rack
    pose: {position: [1.05, 0.0, 0.0], rpy_deg: [0, 0, 0]}
  - {id: box_1, type: small_box, model: "BNA20", on_rack: {rack: rack_r1, level: 0, x_m: -0.5, y_m: -0.35}}
  - {id: box_3, type: small_box, model: "ANC20", on_rack: {rack: rack_r2, level: 0, x_m: 0.3, y_m: -0.4}}
  - {id: box_4, type: small_box, model: "06422", on_rack: {rack: rack_r2, level: 1, x_m: -0.4, y_m: -0.35}}
  - {id: box_5, type: small_box, model: "06432_small", on_rack: {rack: rack_r2, level: 0, x_m: -0.5, y_m: -0.4}}
  - id: pallet_2
    type: pallet
    model: "17306"
    pose: {position: [-2.85, 0.0, 0.0], rpy_deg: [0, 0, 90]}
  - id: person_1
    type: person              # 0.5 x 0.3 x 1.75 m
    pose: {position: [-1.3, -1.05, 0.0], rpy_deg: [0, 0, 0]}
