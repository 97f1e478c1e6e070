# wm_json_bridge parameters (private, ~name). Every key is a field of
# wm_json_bridge.config.BridgeConfig (test_config_yaml.py keeps them equal). Units in the names.

# --- inputs and outputs ---------------------------------------------------------------------------
model_path: ""                    # World Model JSON; "" = no model, documents are not attributed
journal_path: "~/.ros/wm_json_bridge/updates.jsonl"   # durable JSON Lines journal (fsync per cycle)
robot_id: "robot_1"               # named as the source robot in every document
robots: []                        # fleet: robot ids merged into one journal, e.g. [robot_1, robot_2]; [] = one robot (robot_id) on ~inconsistencies
robot_topic: "/{robot}/detector/inconsistencies"   # each fleet robot's InconsistencyArray topic

# --- attribution to World Model objects -------------------------------------------------------------
object_types: [box, pallet]                # node types that can go missing or move
container_types: [rack_level, floor_area]  # node types whose free space can hold unknown objects
attribution_tolerance_m: 0.05     # model boxes grown by this when matching [m] (octree quantisation)
min_overlap_fraction: 0.3         # share of a missing's bounds inside an object to name it (0..1]
moved_max_distance_m: 1.0         # missing + exceeding farther apart than this are no "moved" pair [m]
moved_volume_ratio_max: 3.0       # ... nor if their bounds' volumes differ by more than this factor
merge_exceeding_gap_m: 0.05       # exceedings this close (or overlapping) are one object [m]: regions mode, one box over two free regions; octree mode, a box's pieces cut apart by a post's tolerance ring; 0 = off

# --- deduplication across detection cycles ------------------------------------------------------------
dedup_distance_m: 0.15            # same inconsistency if centres within this [m] ...
dedup_volume_ratio_max: 4.0       # ... and volumes within this factor (and same kind and region)
dedup_max_missed_cycles: 0        # cycles it may be absent before a "cleared" document

# --- confirmation before the first update (live detection: no update for a flicker) -----------------
report_min_cycles: 3              # an inconsistency is reported once seen in this many consecutive cycles (1 = at once)
report_min_age_s: 0.0             # ... spanning at least this long between its first and latest cycle [s]
report_ungrown_min_cycles: 10     # ... this many if its cluster never grew after its first cycle (a glimpse, e.g. a person walking into the view); 0 = off; off when report_min_cycles is 1
report_growing_min_cycles: 2      # ... only this many if its cluster grew at every cycle after its first (each view added evidence); 0 = off, else >= 2

# --- applying confirmed updates to the World Model ------------------------------------------------------
apply_updates: false              # write a new World Model version for confirmed updates
confirm_cycles: 3                 # an update is confirmed after this many cycles seen
versions_dir: ""                  # version files <stem>.v<N>.json; "" = "models" next to the journal
