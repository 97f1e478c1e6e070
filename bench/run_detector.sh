#!/usr/bin/env bash
# Detector benchmark: median detection cycle (compare + cluster + filter) of `fast` and `thesis`
# on 1 to 1024 racks at 2 cm (SCD_BENCH_MAX_RACKS=256 stops earlier), a 1-box change on 64 and 1024
# racks (compared in full and by the incremental cycle), memory per m^2 of rack face, and the real
# FR-079 map with known changes.
# Writes bench/results/detector.md. Run from the workspace root after a build, with
# devel/setup.bash sourced (make bench does both).
set -euo pipefail
export PATH=/usr/bin:$PATH
cd "$(dirname "$0")/.."
exec /usr/bin/python3 bench/detector/run_detector.py "$@"
