#!/usr/bin/env bash
# Runs every benchmark (bench/run_*.sh); each writes its figures to bench/results/<name>.md.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=scripts/ros_env.sh
source scripts/ros_env.sh
mkdir -p bench/results
status=0
for bench in bench/run_*.sh; do
  [ -e "$bench" ] || { echo "no benchmarks found in bench/" >&2; exit 1; }
  echo "== $bench =="
  "$bench" || { echo "$bench failed" >&2; status=1; }
done
echo "figures:"; ls -1 bench/results/*.md
exit "$status"
