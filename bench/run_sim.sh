#!/usr/bin/env bash
# Depth frame render time of the scenario simulator (VGA/QVGA, arm/aisle) -> bench/results/sim.md
set -euo pipefail
cd "$(dirname "$0")/.."
rosrun scenario_sim bench_render --frames 20 --out bench/results/sim.md
