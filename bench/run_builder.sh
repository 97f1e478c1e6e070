#!/usr/bin/env bash
# Octree builder benchmark: per-frame integration time, ours (FastIntegrator) vs liboctomap's
# insertPointCloud, 640x480 / 320x240 at 2 / 5 cm, on synthetic rack frames -> bench/results/builder.md
# Run from the workspace root with devel/setup.bash sourced (as `make bench` does).
# FRAMES / PLAIN_FRAMES: frames timed for ours / for liboctomap (slow at 2 cm).
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p bench/results
exe=$(catkin_find --first-only scd_core bench_builder 2>/dev/null || true)
[ -n "$exe" ] || exe=$(find "${CATKIN_DEVEL_PREFIX:-devel}" -path '*scd_core/bench_builder' -type f | head -1)
[ -x "$exe" ] || { echo "run_builder.sh: bench_builder not built (build the workspace first)" >&2; exit 1; }
"$exe" --frames "${FRAMES:-30}" --plain-frames "${PLAIN_FRAMES:-5}" --out bench/results/builder.md
echo "run_builder.sh: wrote bench/results/builder.md" >&2
# The machine is shared: record how busy it was, since the timings depend on it.
printf '\nLoad average at the end of the run (1/5/15 min): %s\n' "$(cut -d' ' -f1-3 /proc/loadavg)" >> bench/results/builder.md
