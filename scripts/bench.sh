#!/usr/bin/env bash
# Runs every benchmark (bench/run_*.sh); each writes its figures to bench/results/<name>.md.
set -euo pipefail
cd "$(dirname "$0")/.."
# SCD_WS=/tmp/ws_NAME: use that private build (scripts/dev_build.sh NAME) instead of devel/.
if [ -n "${SCD_WS:-}" ]; then
  [ -f "$SCD_WS/devel/setup.bash" ] || { echo "bench.sh: no $SCD_WS/devel/setup.bash" >&2; exit 1; }
  export PATH=/usr/bin:$PATH ROS_HOSTNAME=${ROS_HOSTNAME:-localhost}
  set +u
  # shellcheck disable=SC1091
  source "$SCD_WS/devel/setup.bash"
  set -u
else
  # shellcheck source=scripts/ros_env.sh
  source scripts/ros_env.sh
fi
mkdir -p bench/results
status=0
for bench in bench/run_*.sh; do
  [ -e "$bench" ] || { echo "no benchmarks found in bench/" >&2; exit 1; }
  echo "== $bench =="
  "$bench" || { echo "$bench failed" >&2; status=1; }
done
echo "figures:"; ls -1 bench/results/*.md
exit "$status"
