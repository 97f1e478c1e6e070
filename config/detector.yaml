# detector_node parameters (private namespace), grouped by stage. Load with
#   <rosparam command="load" file="$(dirname)/../config/detector.yaml"/>  (launch/detect.launch does).
# Names match cfg/Detector.cfg; the entries marked [dyn] can also be changed at runtime with
# rqt_reconfigure. Lengths in metres, volumes in m^3, ratios as fractions 0..1.

# --- Input --------------------------------------------------------------------------------------
mode: octree                 # "octree": model_octomap vs target_octomap; "regions": regions vs target_octomap
max_rate_hz: 2.0             # at most this many detection cycles per second on average (> 0); a cycle runs when inputs or settings change
input_timeout_s: 5.0         # [s] warn every this long, naming the topic, while model or target topic has sent no map yet (> 0)
incremental: true            # octree mode: re-compare only where the builder's octomap_changes say the target changed (the
                             #       same result as a full comparison); false = every cycle compares the whole map
changes_topic: ""            # scd_msgs/OctomapChanges topic; "" = octomap_changes beside the target topic (octree_builder's)
target_deltas: true          # octree mode: keep a copy of the target map from the builder's octomap_delta (the same map as each
                             #       full one) and take the full map only to start and after a gap; false = decode each map
delta_topic: ""              # scd_msgs/OctomapDelta topic; "" = octomap_delta beside the target topic (octree_builder's)
fixed_frame: world           # REP 105 fixed frame the octrees must arrive in (map: mobile robot, world: fixed arm); regions and
                             #       searchable files without frame_id are in it; "" = whatever frame the target has
viewpoints_m: []             # [m] [[x, y, z], ...] sensor positions in fixed_frame (a static camera: its one position): a change
                             #       needs a line of sight in the recording that calls the space free; [] = no such test
camera_frame: camera_rgb_optical_frame  # live camera's optical frame (tf, in fixed_frame): a missing cluster needs min_cells cells
                             #       a camera pose looked at head-on (in view, a line of sight, not a grazing ray); "" = no such
                             #       test; no tf (maps from files) = no test either
camera_hfov_deg: 58.0        # [deg] the camera's horizontal field of view (Xtion / Kinect v1)
camera_vfov_deg: 45.0        # [deg] its vertical field of view
camera_max_range_m: 3.5      # [m] farther cells were not in the camera's range
head_on_max_incidence_deg: 60.0  # [deg] a view this far or farther from the surface normal only grazes the surface
exceeding_firm_free_min_fraction: 0.5  # octree mode: an exceeding cluster needs this fraction of its volume firmly free in
                             #       the model (rays that only grazed a surface leave a weak free claim); 0 = no such test
model_firm_free_max_probability: 0.2  # firmly free: model occupancy probability <= this (4+ net misses at miss 0.4)

# --- Regions mode ---------------------------------------------------------------------------------
regions_namespace: /regions  # parameter namespace holding {frame_id, regions: {id: {name, center, size, state}}}
regions_check_period_s: 1.0  # how often the regions params are re-read [s] (also: service ~reload_regions)

# --- Comparison ---------------------------------------------------------------------------------
exceeding_ratio: 0.0         # [dyn] octree: occupied target cell is exceeding if occupied/known model leaves under it <= this;
                             #       regions: free region is exceeding if its occupied fraction > this
missing_ratio: 0.05          # [dyn] octree: occupied model cell is missing if occupied/known target leaves under it <= this;
                             #       regions: occupied region is missing if its occupied fraction < this (0 = never)
tolerance_m: 0.04            # [dyn] pose-error tolerance [m], rounded up to voxels: a cell is inconsistent only if no
                             #       occupied leaf of the other tree lies within it; regions are shrunk by it. Robot recordings:
                             #       their calibration + localisation error; one fixed camera: 0 (detector_fixed_camera.yaml; = SPEC §3)
free_max_probability: 0.45   # [dyn] free leaves are evidence only if occupancy probability <= this (1 = SPEC §3)
occupied_min_probability: 0.6  # [dyn] occupied leaves are evidence only if probability >= this (0 = SPEC §3)
registration_max_shift_m: 0.0  # [dyn] octree mode: register the target onto the model (ICP) before comparing; estimates
                             #       moving the compared space more than this [m] are rejected; 0 = off (default, SPEC)
algorithm: fast              # [dyn] "fast" (near-linear) or "thesis" (the dissertation's nested loops; same results, slow)
num_threads: 2               # [dyn] threads of the fast comparison walk (the same result for any number)

# --- Searchable space ---------------------------------------------------------------------------
searchable_file: ""          # searchable YAML {frame_id, min, max} loaded at start (sets the box below); "" = none
use_searchable_box: false    # [dyn] compare only inside the box below (target frame)
searchable_min_x_m: -1.0     # [dyn] box lower corner [m]
searchable_min_y_m: -1.0     # [dyn]
searchable_min_z_m: -1.0     # [dyn]
searchable_max_x_m: 1.0      # [dyn] box upper corner [m]
searchable_max_y_m: 1.0      # [dyn]
searchable_max_z_m: 1.0      # [dyn]

# --- Clustering ---------------------------------------------------------------------------------
min_extent_m: 0.05           # [dyn] clusters whose bounds' largest side is shorter are dropped [m] (object-sized filter)
min_width_m: 0.04            # [dyn] ... and whose second-largest side is shorter: a line one voxel thick is a cropped edge or a grazing ray [m]
min_cells: 10                # [dyn] clusters with fewer cells are dropped (noise is a handful; one face of a 6 cm object is 9 at 2 cm)
unseen_growth_m: 0.0         # octree mode: a kept cluster continues this far over surface the other map has no evidence
                             #       for (the builder leaves 4 cm + half a voxel unknown in front of each surface) [m]; 0 = off
                             #       (a robot's maps: extent_growth_max_m covers it; the fixed-camera profile: 0.05)
volume_threshold_m3: 0.0     # [dyn] SPEC's filter: clusters with less summed cell volume are dropped [m^3]; 0 = off
extent_center: true          # [dyn] report the centre of the object's extent (cluster bounds, bottom taken down to the
                             #       support it rests on) instead of the volume-weighted cell mean (false = SPEC §3)
extent_growth_max_m: 0.3     # [dyn] with extent_center: the bounds may reach this far past the cells through voxels
                             #       occupied in the cluster's own tree, not in the other; pieces it reaches join (0 = off) [m]
