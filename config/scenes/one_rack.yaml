# One gravity rack with a few STAMINA small boxes and a pallet on the floor in front of it.
# Format: src/scenario_sim/README.md ("Scene YAML"). All lengths [m], angles [deg].
frame_id: world
objects:
  - id: rack_r1
    type: rack
    pose: {position: [0.0, 0.0, 0.0], rpy_deg: [0, 0, 0]}   # footprint centre on the floor
    rack:
      length_m: 2.0            # along rack x (the aisle)
      depth_m: 1.2             # along rack y; the picking side faces -y
      height_m: 2.0            # post height
      level_heights_m: [0.35, 0.85]   # shelf top surfaces, lowest first (two layers of full boxes)
      slope_height_m: 1.45     # top evacuation slope, height of its front edge
      slope_angle_deg: 8.0     # slope rises towards the back (+y)
      post_width_m: 0.06
      shelf_thickness_m: 0.03
  - id: box_b1
    type: small_box
    model: "06432_large"       # 594 x 396 x 314 mm (SPEC §6)
    on_rack: {rack: rack_r1, level: 0, x_m: -0.6}   # resting on shelf level 0, 0.6 m left of centre
  - id: box_b2
    type: small_box
    model: BNA20               # 600 x 400 x 200 mm
    on_rack: {rack: rack_r1, level: 0, x_m: 0.2, yaw_deg: 90}
  - id: box_b3
    type: small_box
    model: ANC20               # 400 x 300 x 200 mm
    on_rack: {rack: rack_r1, level: 1, x_m: 0.0}
  - id: box_b4
    type: small_box
    model: "06422"             # 594 x 396 x 214 mm
    on_rack: {rack: rack_r1, level: slope, x_m: 0.5}   # empty box on the evacuation slope (tilted)
  - id: pallet_p1
    type: pallet
    model: "00081"             # 1150 x 800 x 730 mm
    pose: {position: [2.2, -0.2, 0.0], rpy_deg: [0, 0, 90]}
  - id: person_1
    type: person               # default size 0.5 x 0.3 x 1.75 m
    pose: {position: [-1.6, -0.4, 0.0], rpy_deg: [0, 0, 20]}   # beside the rack end
