#!/usr/bin/env bash
# Builds the whole workspace (Release) with Debian's ROS python, not whatever python3 is first on PATH.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH=/usr/bin:$PATH
# An empty whitelist undoes any package filter left in build/CMakeCache.txt by a partial build.
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release -DCATKIN_WHITELIST_PACKAGES="" \
  -j"${BUILD_JOBS:-2}" "$@"
