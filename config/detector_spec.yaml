# SPEC §3 exactly (the dissertation's semantics with its best ratios, 0 %): load after
# config/detector.yaml to switch the robust extensions off (launch/detect.launch semantics:=spec).
exceeding_ratio: 0.0
missing_ratio: 0.0           # regions mode: then an occupied region is never missing (SPEC's "<")
tolerance_m: 0.0
free_max_probability: 1.0
occupied_min_probability: 0.0
volume_threshold_m3: 0.001
min_extent_m: 0.0           # SPEC filters by summed cell volume only
min_width_m: 0.0
min_cells: 0
extent_center: false         # the volume-weighted mean of the cells
extent_growth_max_m: 0.0     # bounds of the cells
registration_max_shift_m: 0.0
exceeding_firm_free_min_fraction: 0.0  # any free model leaf is evidence, however weak
unseen_growth_m: 0.0         # a cluster is its inconsistent cells only
