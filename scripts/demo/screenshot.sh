#!/usr/bin/env bash
# RViz screenshot of the demo's detections over the "after" cloud (needs a finished scripts/demo.sh).
# usage: scripts/demo/screenshot.sh [octree|regions] [OUT.png]
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
# shellcheck source=scripts/ros_env.sh
source scripts/ros_env.sh
mode=${1:-octree}
png=${2:-$root/demo_output/detections_$mode.png}
out=${DEMO_OUTPUT:-$root/demo_output}
[ -f "$out/after.ot" ] || { echo "run scripts/demo.sh first (no $out/after.ot)" >&2; exit 1; }

display=:$((90 + RANDOM % 9))
port=$((20000 + RANDOM % 20000))
export ROS_MASTER_URI=http://localhost:$port DISPLAY=$display LIBGL_ALWAYS_SOFTWARE=1
pids=()
cleanup() { for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT

Xvfb "$display" -screen 0 1200x800x24 >/dev/null 2>&1 & pids+=($!)
args=(mode:="$mode" target_file:="$out/after.ot")
if [ "$mode" = octree ]; then args+=(model_file:="$out/before.ot"); else args+=(regions_file:="$out/regions.yaml"); fi
roslaunch -p "$port" launch/detect.launch "${args[@]}" >"$out/screenshot_$mode.log" 2>&1 & pids+=($!)
sleep 3
rosrun region_definition_tool merge_clouds "$out/after.bag" -o "$out/after_merged.pcd" --voxel-size-m 0.02 \
  >>"$out/screenshot_$mode.log" 2>&1 & pids+=($!)
rosrun rviz rviz -d config/demo.rviz >>"$out/screenshot_$mode.log" 2>&1 & pids+=($!)
sleep "${SCREENSHOT_WAIT_S:-25}"
import -window root "$png"
echo "wrote $png"
