#!/usr/bin/env bash
# Chooses the default of carve_stop_before_endpoint_m by measurement: two recordings of the same
# rack (scenario_sim, arm sweep, seeds 1 and 2: different noise and calibration error) are built
# with each carve stop; a voxel occupied in one tree and free in the other is a false change for
# the detector ("flip"). Also reports the trees' IoU vs the ground truth, so a stop that merely
# leaves everything unknown shows up. Writes bench/results/builder_carve_stop.md.
# Run from the workspace root with devel/setup.bash sourced. Env: RES (default 0.02), FRAMES (40),
# STOPS (default "0 0.02 0.04 0.06 0.1"), DATA (scratch dir, default /tmp/carve_stop), CALIB (1; 0 =
# render both recordings with --no-calibration-error, OUT=builder_carve_stop_nocalib.md is a good name).
set -euo pipefail
cd "$(dirname "$0")/../.."
res=${RES:-0.02}; frames=${FRAMES:-40}; stops=${STOPS:-0 0.02 0.04 0.06 0.1}; data=${DATA:-/tmp/carve_stop}
calib=${CALIB:-1}; sim_args=(); [ "$calib" = 1 ] || sim_args=(--no-calibration-error)
mkdir -p "$data" bench/results
find_exe() { catkin_find --first-only "$1" "$2" 2>/dev/null || true; }
build=$(find_exe scd_core build_octree); flips=$(find_exe scd_core octree_flips)
iou=$(find_exe scd_core octree_truth_iou)
for e in "$build" "$flips" "$iou"; do [ -x "$e" ] || { echo "carve_stop.sh: build the workspace first" >&2; exit 1; }; done
for seed in 1 2; do
  bag=$data/one_rack_s$seed.bag
  [ -f "$bag" ] || { echo "carve_stop.sh: rendering $bag" >&2
    rosrun scenario_sim make_scenario config/scenes/one_rack.yaml --trajectory arm --seed $seed \
      --frames "$frames" "${sim_args[@]}" --out "$bag" --quiet; }
done
out=bench/results/${OUT:-builder_carve_stop.md}
{
  echo "# Octree builder: carve_stop_before_endpoint_m vs consistency of two recordings"
  echo
  echo "config/scenes/one_rack.yaml, arm sweep, $frames QVGA frames, seeds 1 and 2 (noise, dropouts and"
  echo "calibration error differ; calibration error on: $calib), resolution $res m. flips = max-depth voxels occupied in one tree and free"
  echo "in the other (both directions); IoU = occupied vs ground-truth object voxels (octree_truth_iou)."
  echo
  echo "| carve stop [m] | occupied s1 | occupied s2 | occ s1 & free s2 | occ s2 & free s1 | flips | flips / occupied | IoU s1 | IoU s2 |"
  echo "|---|---|---|---|---|---|---|---|---|"
} > "$out"
for stop in $stops; do
  echo "carve_stop.sh: carve stop $stop m" >&2
  for seed in 1 2; do
    "$build" --bag "$data/one_rack_s$seed.bag" --out "$data/s${seed}_$stop.ot" --resolution "$res" \
      --carve-stop "$stop" 2>/dev/null
  done
  line=$("$flips" "$data/s1_$stop.ot" "$data/s2_$stop.ot" 2>/dev/null)
  get() { echo "$line" | tr ' ' '\n' | sed -n "s/^$1=//p"; }
  i1=$("$iou" "$data/s1_$stop.ot" "$data/one_rack_s1_truth.yaml" 2>/dev/null | awk '{print $4}')
  i2=$("$iou" "$data/s2_$stop.ot" "$data/one_rack_s2_truth.yaml" 2>/dev/null | awk '{print $4}')
  rate=$(awk -v f="$(get flips)" -v a="$(get occupied_a)" -v b="$(get occupied_b)" 'BEGIN{printf "%.3f", f/(a+b)}')
  echo "| $stop | $(get occupied_a) | $(get occupied_b) | $(get occ_a_free_b) | $(get occ_b_free_a) | $(get flips) | $rate | $i1 | $i2 |" >> "$out"
done
echo "carve_stop.sh: wrote $out" >&2
