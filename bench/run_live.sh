#!/usr/bin/env bash
# Live pass latency (issue 11) -> bench/results/live.md: the demo's aisle pass after the changes
# (box_b3 removed, an unmodelled box added; 207 frames at 10 Hz) played by rosbag at real rate into
# build_octree.launch -> detect.launch (model: a pass before the changes) -> wm_bridge.launch.
# Then the same pass with a person walking through the aisle (bench/live/add_walker.py, 1.2 m/s
# against the robot's direction): it must give no World Model update, the placed box must.
# Ground truth: bench/live/first_view.py. Settings (env): LIVE_PUBLISH_RATE_HZ (builder),
# LIVE_DETECTOR_RATE_HZ, LIVE_DETECTOR_PARAMS (YAML lines added to the detector's parameters, e.g.
# "free_max_probability: 0.3"), LIVE_BRIDGE_ARGS (extra wm_bridge.launch args), LIVE_OUT (work
# directory, default /tmp/scd_live_bench; its bags are reused), LIVE_RESULT (report, default
# bench/results/live.md), LIVE_DEVEL (another devel space to source).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
# shellcheck source=scripts/ros_env.sh
source scripts/ros_env.sh
if [ -n "${LIVE_DEVEL:-}" ]; then set +u; source "$LIVE_DEVEL/setup.bash"; set -u; fi  # a private build
out=${LIVE_OUT:-/tmp/scd_live_bench}
publish_hz=${LIVE_PUBLISH_RATE_HZ:-0}
detector_hz=${LIVE_DETECTOR_RATE_HZ:-10}
extra_bridge=${LIVE_BRIDGE_ARGS:-}
mkdir -p "$out"
model=$root/config/world_model_example.json
pass=(--trajectory aisle --frames 0 --decimate 3 --seed 2)
if [ ! -e "$out/after.bag" ]; then
  rosrun wm_json_bridge wm_to_scene "$model" -o "$out/before_scene.yaml"
  rosrun wm_json_bridge wm_to_scene "$model" -o "$out/after_scene.yaml" --remove box_b3 --add-box box_new:BNA20:2.2,-0.32,0.35
  rosrun scenario_sim make_scenario "$out/before_scene.yaml" --trajectory aisle --frames 40 --seed 1 --quiet --out "$out/before.bag"
  rosrun scenario_sim make_scenario "$out/after_scene.yaml" "${pass[@]}" --quiet --out "$out/after.bag"
  rosrun scd_core build_octree --bag "$out/before.bag" --out "$out/before.ot" --resolution 0.02
  bench/live/first_view.py "$out/after_scene.yaml" "${pass[@]}" --object box_new --json "$out/view_added.json"
  bench/live/first_view.py "$out/before_scene.yaml" "${pass[@]}" --object box_b3 --json "$out/view_removed.json"
fi
if [ ! -e "$out/walker.bag" ]; then
  bench/live/add_walker.py "$out/after_scene.yaml" "$out/walker_scene.yaml" >"$out/walker_bounds.txt"
  rosrun scenario_sim make_scenario "$out/walker_scene.yaml" "${pass[@]}" --quiet --out "$out/walker.bag"
fi
sed "s/^publish_rate_hz: .*/publish_rate_hz: $publish_hz/" config/builder.yaml >"$out/builder.yaml"
sed "s/^max_rate_hz: .*/max_rate_hz: $detector_hz/" config/detector.yaml >"$out/detector.yaml"
extra_detector=${LIVE_DETECTOR_PARAMS:-}
if [ -n "$extra_detector" ]; then
  # A later key wins when rosparam reads the file: each line overrides the default above it.
  printf '%s\n' "$extra_detector" >>"$out/detector.yaml"
fi
settings="Builder publish_rate_hz $publish_hz (0: after every cloud), detector max_rate_hz $detector_hz${extra_detector:+ + $extra_detector}, bridge defaults${extra_bridge:+ + $extra_bridge}, 2 cm, QVGA, bag at rate 1."
last_stamp=$(/usr/bin/python3 -c "import json; print(json.load(open('$out/view_added.json'))['frame_stamps_s'][-1])")

# One pass through its own roscore, bridge, detector and builder: $1 name, $2 bag; the rest are
# report.py arguments.
live_pass() {
  local name=$1 bag=$2
  shift 2
  rm -f "$out/journal_$name.jsonl"*
  local port=$((20000 + RANDOM % 20000))
  local load_start
  load_start=$(cut -d' ' -f1-3 /proc/loadavg)
  export ROS_MASTER_URI=http://localhost:$port
  roscore -p "$port" >"$out/roscore_$name.log" 2>&1 &
  pids=($!)
  sleep 3
  rosparam set /use_sim_time true  # before any node starts: every node then runs on the bag's clock
  # shellcheck disable=SC2086
  roslaunch launch/wm_bridge.launch model:="$model" journal:="$out/journal_$name.jsonl" $extra_bridge >"$out/bridge_$name.log" 2>&1 &
  pids+=($!)
  roslaunch launch/detect.launch model_file:="$out/before.ot" target_topic:=/octomap_full config:="$out/detector.yaml" >"$out/detector_$name.log" 2>&1 &
  pids+=($!)
  sleep 5
  bench/live/record_live.py --until-s "$(/usr/bin/python3 -c "print($last_stamp + 3.0)")" --out "$out/record_$name.json" &
  local recorder=$!
  # The raw cycles too: bench/live/replay_bridge.py re-runs the bridge on them with other settings.
  rosbag record -q -O "$out/inconsistencies_$name.bag" /detector/inconsistencies >"$out/rosbag_$name.log" 2>&1 &
  pids+=($!)
  roslaunch launch/build_octree.launch bag:="$bag" resolution:=0.02 config:="$out/builder.yaml" exit_at_end:=true >"$out/builder_$name.log" 2>&1 &
  pids+=($!)
  wait "$recorder"
  stop_nodes
  bench/live/report.py --view-added "$out/view_added.json" --view-removed "$out/view_removed.json" \
    --record "$out/record_$name.json" --added-id box_new --added-center 2.2,-0.32,0.45 --removed-id box_b3 \
    --rate-hz "$detector_hz" --settings "$settings" --load "$load_start at its start, $(cut -d' ' -f1-3 /proc/loadavg) at its end" \
    --out "$out/$name.md" "$@"
}
stop_nodes() {
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  pids=()
}
pids=()
trap stop_nodes EXIT
# The builder alone on the pass at half rate, every map recorded: bench/live/stages.py compares
# them frame by frame with what the live chain did (where the added box's latency goes).
record_maps() {
  local port=$((20000 + RANDOM % 20000))
  export ROS_MASTER_URI=http://localhost:$port
  roscore -p "$port" >"$out/roscore_maps.log" 2>&1 &
  pids=($!)
  sleep 3
  rosparam set /use_sim_time true
  rosbag record -q -O "$out/maps.bag" /octomap_full >"$out/rosbag_maps.log" 2>&1 &
  pids+=($!)
  roslaunch launch/build_octree.launch bag:="$out/after.bag" resolution:=0.02 config:="$out/builder.yaml" rate:=0.5 \
    exit_at_end:=true >"$out/builder_maps.log" 2>&1 || true
  sleep 2
  stop_nodes
}
live_pass aisle "$out/after.bag"
live_pass walker "$out/walker.bag" --title "The same pass with a person walking through the aisle" \
  --walker-bounds="$(cat "$out/walker_bounds.txt")"
record_maps
bench/live/stages.py --maps "$out/maps.bag" --model "$out/before.ot" --view "$out/view_added.json" --object box_new \
  --truth "$out/after_truth.yaml" --live-cycles "$out/inconsistencies_aisle.bag" --wm-model "$model" \
  --out "$out/stages.md" >/dev/null
cat "$out/aisle.md" <(echo) "$out/walker.md" <(echo) "$out/stages.md" >"${LIVE_RESULT:-bench/results/live.md}"
