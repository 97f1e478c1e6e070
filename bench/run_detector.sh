#!/usr/bin/env bash
# Detector benchmark: median detection cycle (compare + cluster + filter) of `fast` and `thesis`
# on 1, 4, 16, 64 racks at 2 cm, and on the real FR-079 map with known changes.
# Writes bench/results/detector.md. Run from the workspace root after a build, with
# devel/setup.bash sourced (make bench does both).
set -euo pipefail
export PATH=/usr/bin:$PATH
cd "$(dirname "$0")/.."
exec /usr/bin/python3 bench/detector/run_detector.py "$@"
