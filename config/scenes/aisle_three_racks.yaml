# A straight line of three gravity racks and two floor pallets along an aisle (SPEC §6 layout),
# for the aisle trajectory: make_scenario aisle_three_racks.yaml --trajectory aisle --rack rack_r2
frame_id: world
objects:
  - {id: rack_r1, type: rack, pose: {position: [-2.2, 0.0, 0.0]}}
  - {id: rack_r2, type: rack, pose: {position: [0.0, 0.0, 0.0]}}
  - {id: rack_r3, type: rack, pose: {position: [2.2, 0.0, 0.0]}}
  - {id: box_r1_a, type: small_box, model: BNA20, on_rack: {rack: rack_r1, level: 0, x_m: -0.5, y_m: -0.3}}
  - {id: box_r1_b, type: small_box, model: BNA20, on_rack: {rack: rack_r1, level: 0, x_m: 0.2, y_m: -0.3}}
  - {id: box_r1_c, type: small_box, model: ANC20, on_rack: {rack: rack_r1, level: 1, x_m: -0.3, y_m: -0.35}}
  - {id: box_r1_d, type: small_box, model: ANC20, on_rack: {rack: rack_r1, level: slope, x_m: 0.4}}
  - {id: box_r2_a, type: small_box, model: "06432_large", on_rack: {rack: rack_r2, level: 0, x_m: -0.6, y_m: -0.3}}
  - {id: box_r2_b, type: small_box, model: "06422", on_rack: {rack: rack_r2, level: 0, x_m: 0.1, y_m: -0.3}}
  - {id: box_r2_c, type: small_box, model: "06432_small", on_rack: {rack: rack_r2, level: 1, x_m: 0.5, y_m: -0.4}}
  - {id: box_r3_a, type: small_box, model: BNA20, on_rack: {rack: rack_r3, level: 0, x_m: 0.0, y_m: -0.3}}
  - {id: box_r3_b, type: small_box, model: ANC20, on_rack: {rack: rack_r3, level: 1, x_m: -0.5, y_m: -0.35}}
  - {id: box_r3_c, type: small_box, model: ANC20, on_rack: {rack: rack_r3, level: 1, x_m: 0.3, y_m: -0.35}}
  - {id: pallet_p1, type: pallet, model: "63396", pose: {position: [4.4, -0.1, 0.0], rpy_deg: [0, 0, 90]}}
  - {id: pallet_p2, type: pallet, model: "17306", pose: {position: [-4.4, -0.1, 0.0], rpy_deg: [0, 0, 90]}}
