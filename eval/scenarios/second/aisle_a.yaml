# Second set, aisle pair: two 2.0 m racks in a line along the aisle and two floor pallets
# (SPEC section 6 models), recorded by the mobile-robot pass (--trajectory aisle). aisle_b: the
# 63396 pallet is taken away from the floor, a person stands in the aisle, one box is removed
# and one added. Also scored in regions mode (regions_aisle.yaml, built from this scene).
frame_id: world
objects:
  - id: rack_r1
    type: rack
    pose: {position: [-1.05, 0.0, 0.0], rpy_deg: [0, 0, 0]}
  - id: rack_r2
    type: rack
    pose: {position: [1.05, 0.0, 0.0], rpy_deg: [0, 0, 0]}
  - {id: box_1, type: small_box, model: "BNA20", on_rack: {rack: rack_r1, level: 0, x_m: -0.5, y_m: -0.35}}
  - {id: box_2, type: small_box, model: "06432_large", on_rack: {rack: rack_r1, level: 1, x_m: 0.4, y_m: -0.35}}
  - {id: box_3, type: small_box, model: "ANC20", on_rack: {rack: rack_r2, level: 0, x_m: 0.3, y_m: -0.4}}
  - {id: box_4, type: small_box, model: "06422", on_rack: {rack: rack_r2, level: 1, x_m: -0.4, y_m: -0.35}}
  - id: pallet_1
    type: pallet
    model: "63396"            # 1200 x 1000 x 910 mm
    pose: {position: [2.85, 0.0, 0.0], rpy_deg: [0, 0, 90]}
  - id: pallet_2
    type: pallet
    model: "17306"            # 1130 x 970 x 700 mm
    pose: {position: [-2.85, 0.0, 0.0], rpy_deg: [0, 0, 90]}
