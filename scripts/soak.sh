#!/usr/bin/env bash
# `make soak` (issue 12, not in CI): the live chain on a looping aisle recording for 10 minutes,
# at 30 Hz QVGA and at 15 Hz VGA, one after the other; figures and RSS plots to bench/results/soak_*.
# SOAK_DURATION_S shortens it (CI runs a 60 s version as a test: tests/test_soak.py).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
# shellcheck source=scripts/ros_env.sh
source scripts/ros_env.sh
duration=${SOAK_DURATION_S:-600}
status=0
for case in "qvga 30" "vga 15"; do
  read -r res hz <<<"$case"
  echo "== soak: ${res^^} at $hz Hz for $duration s =="
  bench/soak/soak.py --duration-s "$duration" --resolution "$res" --rate-hz "$hz" \
    --out "bench/results/soak_${res}_${hz}hz" || status=$?
done
exit "$status"
