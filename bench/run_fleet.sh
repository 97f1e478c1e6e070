#!/usr/bin/env bash
# Fleet figure (issue 11): how many robots at 15 Hz QVGA this machine sustains with no growing
# queue, and the CPU per robot; writes bench/results/fleet.md (+ .json). About 3-5 minutes.
# FLEET_WORK: bags/model/logs (kept and reused), FLEET_MAX_ROBOTS (5), FLEET_RESULT (report path).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -z "${ROS_DISTRO:-}" ] && [ -z "${CMAKE_PREFIX_PATH:-}" ]; then source scripts/ros_env.sh; fi
export PATH=/usr/bin:$PATH ROS_HOSTNAME=${ROS_HOSTNAME:-localhost}
exec /usr/bin/python3 bench/fleet/fleet_bench.py --work "${FLEET_WORK:-/tmp/scd_fleet_bench}" \
  --max-robots "${FLEET_MAX_ROBOTS:-5}" --out "${FLEET_RESULT:-bench/results/fleet.md}"
