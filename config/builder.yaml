# Parameters of octree_builder_node (load into its private namespace; names as octomap_server's
# where it has one). Every key here is read by src/spatial_change_detection/src/builder/
# builder_params.cpp; test/builder/test_builder_inputs.cpp checks the two agree.

# --- map ----------------------------------------------------------------------------------------
frame_id: world               # fixed frame of the map; clouds are transformed into it by tf
resolution: 0.05              # [m] leaf edge length (0.02 for small boxes, 0.05 for racks)

# --- sensor model: log-odds update with clamping (dissertation eq. 3.2-3.4) -------------------
# Also at runtime: dynamic_reconfigure server ~sensor_model (cfg/OctreeBuilder.cfg, same names).
sensor_model:
  hit: 0.7                    # P(occupied) of a voxel holding an endpoint, in (0.5, 1)
  miss: 0.4                   # P(occupied) of a voxel a ray passes through, in (0, 0.5)
  min: 0.12                   # lower clamping probability, 0 < min < max
  max: 0.97                   # upper clamping probability, min < max < 1
  max_range: -1.0             # [m] rays are cut here, farther endpoints not marked; -1 = unlimited

# --- searchable space: only voxels inside this box are updated ---------------------------------
searchable_space_file: ""     # searchable-space YAML (frame_id, min, max); wins over the lists below
crop_margin_m: 0.15           # [m] the map is built this far beyond the searchable box (the detector compares
                              #     inside the exact box but needs the support just below a box); 0 = crop at the box
searchable_space:
  min: []                     # [m] [x, y, z] lower corner in frame_id; [] together with max = no box
  max: []                     # [m] [x, y, z] upper corner in frame_id

# --- integration ---------------------------------------------------------------------------------
num_threads: 2                # integration threads, 1..16 (keys, ray casts, read-out and tree update; same tree for any)
# ray_cast: the same tree as liboctomap's insertPointCloud(discretize = true). projective: organised
# clouds (depth_image_proc) are integrated as depth images, one projection per voxel of the view
# (not bit-identical; IoU and ms per frame in bench/results/builder.md); unorganised clouds are ray cast.
integration_scheme: ray_cast
tf_queue_size: 5              # clouds waiting for their transform; older ones are dropped (and counted)
max_pose_jump_m: 0.5          # [m] a cloud whose sensor moved more than this since the previous cloud is
                              #     refused and counted (a tf glitch), not integrated; 0 = no check
# [m] >= 0: free-space carving of each ray ends this far before its endpoint, so rays ending just
# behind a surface do not carve its noisy neighbourhood. 0 = octomap_server/liboctomap behaviour.
# Measured on two recordings of one rack (bench/builder/carve_stop.sh, doc/octree_builder.md):
# 0.04 m at 2 cm cut occupied-in-one/free-in-the-other voxels by 44 % (sensor noise only).
carve_stop_before_endpoint_m: 0.04

# --- output ----------------------------------------------------------------------------------------
publish_rate_hz: 1.0          # [Hz] octomap_binary / octomap_full (latched) rate; <= 0: after every cloud once caught up
                              #     (while clouds wait: at least every 0.5 s); each only while subscribed
save_path: octree.ot          # file for ~save and save_on_shutdown; .ot = full, .bt = binary
save_dir: ""                  # ~save writes only inside this directory; "" = the directory of save_path at start
save_on_shutdown: false       # write save_path when the node exits (Ctrl-C / end of launch)
