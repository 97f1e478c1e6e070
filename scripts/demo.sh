#!/usr/bin/env bash
# The whole story on the example World Model (config/world_model_example.json):
#   1. reality drifts from the model: box_b3 is taken away, an unmodelled box is put on rack_r2;
#   2. a robot drives along the aisle twice (simulated RGB-D recordings: before and after);
#   3. each recording becomes an octree (build_octree);
#   4. the detector compares them in octree mode, and the "after" octree with regions generated
#      from the World Model (regions mode);
#   5. the live ROS chain (file2octomap_msg -> detector_node -> wm_json_bridge) turns the
#      inconsistencies into JSON World Model updates naming the objects, in a durable journal;
#   6. the same while the robot drives: the map grows and updates arrive as it goes, with the
#      frames from first view to update (bench/run_live.sh).
# Output: demo_output/ (bags, octrees, reports, journal). Run through `make demo`.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
# shellcheck source=scripts/ros_env.sh
source scripts/ros_env.sh

out=${DEMO_OUTPUT:-$root/demo_output}
model=$root/config/world_model_example.json
mkdir -p "$out"
rm -f "$out"/journal_*.jsonl*
step() { printf '\n== %s ==\n' "$*"; }

step "1. scenes: the World Model, and reality after people moved boxes"
rosrun wm_json_bridge wm_validate "$model"
rosrun wm_json_bridge wm_to_scene "$model" -o "$out/before_scene.yaml"
rosrun wm_json_bridge wm_to_scene "$model" -o "$out/after_scene.yaml" \
  --remove box_b3 --add-box box_new:BNA20:2.2,-0.32,0.35
echo "reality: box_b3 removed; unmodelled box 'box_new' (BNA20) on rack_r2 level 0"

step "2. two simulated aisle passes (Kinect-like noise, a different calibration error each)"
rosrun scenario_sim make_scenario "$out/before_scene.yaml" --trajectory aisle --frames 40 --seed 1 --out "$out/before.bag"
rosrun scenario_sim make_scenario "$out/after_scene.yaml" --trajectory aisle --frames 40 --seed 2 --out "$out/after.bag"

step "3. octrees from the recordings (2 cm, full .ot: the detector weighs each leaf's probability)"
rosrun scd_core build_octree --bag "$out/before.bag" --out "$out/before.ot" --resolution 0.02
rosrun scd_core build_octree --bag "$out/after.bag" --out "$out/after.ot" --resolution 0.02

step "4. offline detection, both modes"
rosrun wm_json_bridge wm_to_regions "$model" --out "$out/regions.yaml"
rosrun scd_core detect --model "$out/before.ot" --target "$out/after.ot" --json "$out/octree_mode.json"
rosrun scd_core detect --regions "$out/regions.yaml" --target "$out/after.ot" --json "$out/regions_mode.json"
scripts/demo/print_report.py "$out/octree_mode.json" "octree mode (before.ot vs after.ot)"
scripts/demo/print_report.py "$out/regions_mode.json" "regions mode (World Model regions vs after.ot)"

step "5. live: detector_node + wm_json_bridge -> JSON World Model updates"
port=$((20000 + RANDOM % 20000))
export ROS_MASTER_URI=http://localhost:$port
run_live() {  # mode, extra detect.launch args...
  local mode=$1; shift
  # One journal per mode: the bridge tracks inconsistencies across cycles, and a switch of mode
  # would otherwise read as every earlier inconsistency disappearing.
  local journal=$out/journal_$mode.jsonl
  roslaunch -p "$port" launch/demo.launch mode:="$mode" journal:="$journal" "$@" >"$out/live_$mode.log" 2>&1 &
  local launch_pid=$!
  if ! scripts/demo/wait_for_journal.py "$journal" 1 90; then
    echo "no World Model update arrived in live $mode mode; see $out/live_$mode.log" >&2
  fi
  sleep 2  # let the bridge finish the cycle it is writing
  kill -INT "$launch_pid" 2>/dev/null || true
  wait "$launch_pid" 2>/dev/null || true
}
run_live octree model_file:="$out/before.ot" target_file:="$out/after.ot"
run_live regions regions_file:="$out/regions.yaml" target_file:="$out/after.ot"

for mode in octree regions; do
  step "World Model updates, $mode mode (journal: $out/journal_$mode.jsonl)"
  rosrun wm_json_bridge wm_journal "$out/journal_$mode.jsonl"
done

step "6. live: the robot drives the aisle after the changes, the map grows, updates arrive as it goes"
# The live bench's chain (bench/run_live.sh): rosbag at real rate -> builder (publishing after
# every cloud) -> detector (10 Hz) -> bridge; frames from first view to update.
LIVE_OUT="$out/live" LIVE_RESULT="$out/live.md" bench/run_live.sh >"$out/live.log" 2>&1 ||
  echo "the live pass failed; see $out/live.log" >&2
if [ -f "$out/live.md" ]; then
  sed -n '/^| change/,/^$/p' "$out/live.md"
  grep '^World Model updates' "$out/live.md" || true
fi
echo
echo "demo output in $out"
