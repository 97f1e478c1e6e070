#!/usr/bin/env bash
# Octree builder benchmark: per-frame integration time, ours (FastIntegrator) vs liboctomap's
# insertPointCloud (plain and discretize) on synthetic rack frames (640x480 / 320x240, 2 / 5 cm),
# a far aisle frame and a real Kinect frame, plus the ray-cap comparison -> bench/results/builder.md
# Run from the workspace root with devel/setup.bash sourced (as `make bench` does).
# FRAMES / PLAIN_FRAMES: frames timed for ours / for liboctomap (slow at 2 cm); PROFILE_FRAMES:
# frames of the per-stage profile appended at the end (rack and uncapped aisle, 2 and 1 threads).
# REAL_PCD: the real frame, read in place (default ../shared/data/mosd/learn33.pcd); if it is
# absent the benchmark runs without it and says so in the results.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p bench/results
exe=$(catkin_find --first-only scd_core bench_builder 2>/dev/null || true)
[ -n "$exe" ] || exe=$(find "${CATKIN_DEVEL_PREFIX:-devel}" -path '*scd_core/bench_builder' -type f | head -1)
[ -x "$exe" ] || { echo "run_builder.sh: bench_builder not built (build the workspace first)" >&2; exit 1; }
real=${REAL_PCD:-../shared/data/mosd/learn33.pcd}
tmp=$(mktemp -d /tmp/scd_bench_builder.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
real_args=(--real-absent "$real not found")
if [ -f "$real" ]; then
  # bench_builder reads only x y z float32 PCDs; scd_common's reader knows binary_compressed.
  /usr/bin/python3 - "$real" "$tmp/real.pcd" <<'PY'
import sys
import numpy as np
from scd_common.pcd import read_pcd_xyz, write_pcd
points = read_pcd_xyz(sys.argv[1])
write_pcd(sys.argv[2], points[np.isfinite(points).all(axis=1)])
PY
  real_args=(--real-pcd "$tmp/real.pcd" --real-name "$(basename "$real")")
else
  echo "run_builder.sh: real frame $real not found; running without it" >&2
fi
"$exe" --frames "${FRAMES:-30}" --plain-frames "${PLAIN_FRAMES:-5}" "${real_args[@]}" --out bench/results/builder.md
# Per-stage medians of ours, so the results say where a frame's time goes (issue 13's profile).
{
  printf '\n## Where the time goes: ours per stage, 640x480 @ 2 cm, median of %s frames\n\n' "${PROFILE_FRAMES:-20}"
  printf 'prepare = points to keys and endpoint dedup; cast = ray walks marking free voxels; sort = free voxels to Morton-ordered update codes (the grid read-out); update = the one batched tree descent. Every stage runs on the given threads. CPU = CPU time of the process in the stage, all threads (wall above CPU: waits for a core; CPU above wall: both threads at work). Projective (the frames as depth images): prepare = pixels to keys and sorted occupied codes; cast = the projection pass (depth pyramid, dilated images, node walk, brick tests); sort = merging free and occupied codes.\n\n'
  for scheme in ray_cast projective; do
    for scene in rack aisle; do
      for threads in 2 1; do
        printf -- '- %s, %s, ' "$scheme" "$([ "$scene" = aisle ] && echo 'aisle (uncapped)' || echo rack)"
        "$exe" --profile 640x480 --resolution 0.02 --scene "$scene" --threads "$threads" \
          --frames "${PROFILE_FRAMES:-20}" --scheme "$scheme" 2>/dev/null
      done
    done
  done
} >> bench/results/builder.md
echo "run_builder.sh: wrote bench/results/builder.md" >&2
# The machine is shared: record how busy it was, since the timings depend on it.
printf '\nLoad average at the end of the run (1/5/15 min): %s\n' "$(cut -d' ' -f1-3 /proc/loadavg)" >> bench/results/builder.md
