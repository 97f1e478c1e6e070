#!/usr/bin/env bash
# Builds the workspace into a private build/devel pair under /tmp/ws_NAME, so several people (or
# agents) can build the same checkout at once without sharing build/ and devel/.
# Usage: scripts/dev_build.sh NAME [extra catkin_make arguments, e.g. a target or -j1]
# Then:  source /tmp/ws_NAME/devel/setup.bash
set -euo pipefail
name=${1:?usage: dev_build.sh NAME [catkin_make args]}
shift
root=$(cd "$(dirname "$0")/.." && pwd)
export PATH=/usr/bin:$PATH
exec catkin_make -C "$root" --build "/tmp/ws_$name/build" \
  -DCATKIN_DEVEL_PREFIX="/tmp/ws_$name/devel" -DPYTHON_EXECUTABLE=/usr/bin/python3 "$@"
