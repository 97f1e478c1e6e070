#!/usr/bin/env python3
"""Ground truth of a live pass: the frame where the camera first sees the place of each change.

For an object added, the frames are those of the pass itself (its scene); for an object removed,
the same pass rendered in the scene before the change (same seed: same trajectory and calibration
error), where the object still stands. A frame sees the object when at least --min-pixels pixels'
nearest surface, within the sensor's range, belongs to it (noise-free ray cast, true camera pose).

Usage: first_view.py SCENE.yaml --object ID [--object ID ...] --trajectory aisle --frames 0
       --decimate 3 --seed S --out view.json   (the make_scenario options of the pass)
Writes {"frame_stamps_s": [bag time of each frame], "objects": {ID: {"frame": index in the pass or
null, "stamp_s": its bag time, "pixels": [per frame]}}}.
"""
import argparse
import json
import sys

from scenario_sim.camera import cast_rays
from scenario_sim.cli import build_parser, config_from_args
from scenario_sim.scenario import Scenario
from scenario_sim.scene import load_scene

BAG_START_S = 1700000000.0  # scenario_sim's bag time origin (bag_writer.DEFAULT_START_S)


def pixels_on(scenario, object_ids):
    """Per rendered frame: {object id: pixels whose nearest in-range surface is that object}."""
    prims = scenario.scene.primitives()
    owner = [p.object_id for p in prims]
    cam = scenario.camera
    for k in scenario.frame_indices:
        sample = scenario.samples[k]
        pose = scenario.nominal_world_from_optical(sample) @ scenario.calibration_offset
        hits = cast_rays(prims, pose, scenario._rays, cam)
        valid = (hits.index >= 0) & (hits.depth_m >= cam.min_range_m) & (hits.depth_m <= cam.max_range_m)
        counts = {}
        for oid in object_ids:
            mask = [i for i, o in enumerate(owner) if o == oid]
            counts[oid] = int(sum(int(((hits.index == i) & valid).sum()) for i in mask))
        yield sample.t_s, counts


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--object", action="append", required=True, help="object id (repeat)")
    p.add_argument("--min-pixels", type=int, default=50, help="pixels on the object that count as seeing it")
    p.add_argument("--json", required=True, help="output JSON")
    args, rest = p.parse_known_args(argv)
    sim_args = build_parser().parse_args(rest + ["--out", "unused.bag"])
    scenario = Scenario(load_scene(sim_args.scene), config_from_args(sim_args))
    result = {oid: {"frame": None, "stamp_s": None, "pixels": []} for oid in args.object}
    stamps = []
    for index, (t_s, counts) in enumerate(pixels_on(scenario, args.object)):
        stamps.append(BAG_START_S + t_s)
        for oid, n in counts.items():
            entry = result[oid]
            entry["pixels"].append(n)
            if entry["frame"] is None and n >= args.min_pixels:
                entry["frame"], entry["stamp_s"] = index, BAG_START_S + t_s
    with open(args.json, "w") as f:
        json.dump({"min_pixels": args.min_pixels, "frame_stamps_s": stamps, "objects": result}, f)
    for oid, entry in result.items():
        print("first view of %s: frame %s" % (oid, entry["frame"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
