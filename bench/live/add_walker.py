#!/usr/bin/env python3
"""Adds a person walking through the aisle to a scenario_sim scene (issue 11: transient objects).

Usage: add_walker.py SCENE.yaml OUT.yaml [--from X,Y] [--to X,Y] [--start-s S] [--speed-mps V]
Writes OUT.yaml (the scene plus `person_walker` with a trajectory) and prints the space the person
sweeps, "x0,y0,z0,x1,y1,z1" [m] (bench/live/report.py --walker-bounds).
"""
import argparse
import sys

import yaml
from scenario_sim import catalog
from scenario_sim.motion import MotionPath

WALKER_ID = "person_walker"


def xy(text):
    x, y = (float(v) for v in text.split(","))
    return [x, y, 0.0]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scene")
    p.add_argument("out")
    p.add_argument("--from", dest="start", type=xy, default=xy("5.0,-1.2"), help="start X,Y [m, world]")
    p.add_argument("--to", dest="end", type=xy, default=xy("-4.0,-1.2"), help="end X,Y [m, world]")
    p.add_argument("--start-s", type=float, default=4.0, help="when it sets off [s of the recording]")
    p.add_argument("--speed-mps", type=float, default=1.2, help="walking speed [m/s]")
    a = p.parse_args(argv)
    with open(a.scene) as f:
        scene = yaml.safe_load(f)
    path = MotionPath([a.start, a.end], a.speed_mps, a.start_s)
    # Facing along the walk: the person's 0.5 m width across the aisle, 0.3 m along it.
    scene["objects"].append({"id": WALKER_ID, "type": "person", "trajectory": {
        "waypoints": [a.start, a.end], "speed_mps": a.speed_mps, "start_s": a.start_s, "rpy_deg": [0, 0, 90]}})
    with open(a.out, "w") as f:
        yaml.safe_dump(scene, f, sort_keys=False)
    l, w, h = catalog.DEFAULT_SIZES_M["person"]
    lo, hi = path.swept_bounds([w / 2, l / 2, h / 2])  # yawed 90 deg: its length runs across the aisle
    print(",".join("%.3f" % v for v in list(lo) + list(hi)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
