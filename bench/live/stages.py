#!/usr/bin/env python3
"""Where an added object's live latency goes, stage by stage, frame by frame -> markdown.

Usage: stages.py --maps maps.bag --model before.ot --view view_added.json --object ID
       --truth after_truth.yaml --live-cycles inconsistencies_aisle.bag --out stages.md
       [--before 2 --after 14] [--detect-arg=--min-cells=10 ...]
maps.bag holds the builder's /octomap_full after every cloud (bench/live/record_maps.sh plays the
pass slowly, so none is skipped). For each frame around the first view it gives: the object's
pixels; the map's occupied leaves inside the object's box; the detect CLI on (model, that map)
with the size filter off and on (the biggest exceeding cluster over the box: cells, sides against
min_extent / min_width / min_cells); the live detector's cycle of that frame, if one ran; and
when the bridge (defaults) reports the object, both on the live cycles and on one cycle per frame
(a detector that never skips a map).
"""
import argparse
import array
import bisect
import json
import os
import subprocess
import sys
import tempfile

import rosbag
import yaml
from octree_body import leaves_in_box, logit, write_ot
from wm_json_bridge.bridge import Bridge
from wm_json_bridge.config import BridgeConfig
from wm_json_bridge.detections import Cycle, Detection
from wm_json_bridge.ros_node import cycle_from_msg

OCCUPIED_MIN_PROBABILITY = 0.6  # detector.yaml's occupied_min_probability


def object_box(truth_path, object_id):
    with open(truth_path) as f:
        for obj in yaml.safe_load(f)["objects"]:
            if obj["id"] == object_id:
                return obj["aabb"]["min"], obj["aabb"]["max"]
    raise SystemExit("object %s not in %s" % (object_id, truth_path))


def overlaps(c_min, c_max, lo, hi):
    return all(c_min[a] <= hi[a] and c_max[a] >= lo[a] for a in range(3))


def detect(model, target_ot, extra, workdir):
    out = os.path.join(workdir, "detect.json")
    subprocess.run(["rosrun", "scd_core", "detect", "--model", model, "--target", target_ot, "--json", out] + extra,
                   check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        return json.load(f)["clusters"]


def on_object(clusters, lo, hi):
    """Exceeding clusters over the box, biggest first."""
    hits = [c for c in clusters if c["kind"] == "exceeding" and overlaps(c["min"], c["max"], lo, hi)]
    return sorted(hits, key=lambda c: -c["cells"])


def describe(clusters):
    if not clusters:
        return "-"
    c = clusters[0]
    sides = sorted((c["max"][a] - c["min"][a] for a in range(3)), reverse=True)
    more = " (+%d)" % (len(clusters) - 1) if len(clusters) > 1 else ""
    return "%d c, %.2f x %.2f m%s" % (c["cells"], sides[0], sides[1], more)


def detection(c):
    return Detection(kind=c["kind"], center=tuple(c["center"]), volume_m3=c["volume"], min=tuple(c["min"]),
                     max=tuple(c["max"]), cell_count=c["cells"])


def report_stamp(cycles, model_path, lo, hi):
    """Stamp of the first cycle at which the bridge (defaults) writes a detected update over the box."""
    with tempfile.TemporaryDirectory() as tmp:
        bridge = Bridge(BridgeConfig.from_dict({"model_path": model_path,
                                                "journal_path": os.path.join(tmp, "j.jsonl")}))
        try:
            for cycle in cycles:
                docs, _ = bridge.process(cycle)
                for d in docs:
                    if d.get("event") == "detected" and d["kind"] == "exceeding" and \
                            overlaps(d["bounds"]["min"], d["bounds"]["max"], lo, hi):
                        return cycle.stamp_s
        finally:
            bridge.close()
    return None


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("--maps", "--model", "--view", "--object", "--truth", "--live-cycles", "--wm-model", "--out"):
        p.add_argument(name, required=True)
    p.add_argument("--before", type=int, default=2, help="frames before the first view")
    p.add_argument("--after", type=int, default=14, help="frames after it")
    p.add_argument("--detect-arg", action="append", default=[], help="extra detect CLI argument")
    a = p.parse_args()
    view = json.load(open(a.view))
    stamps = view["frame_stamps_s"]
    first = view["objects"][a.object]["frame"]
    pixels = view["objects"][a.object]["pixels"]
    lo, hi = object_box(a.truth, a.object)
    frame_of = lambda t: bisect.bisect_right(stamps, t + 1e-6) - 1  # noqa: E731
    window = range(max(0, first - a.before), min(len(stamps), first + a.after + 1))
    live = {}
    with rosbag.Bag(a.live_cycles) as bag:
        live_cycles = [cycle_from_msg(m, "/detector") for _, m, _ in bag.read_messages()]
    for c in live_cycles:
        live[frame_of(c.stamp_s)] = c
    occ_min = logit(OCCUPIED_MIN_PROBABILITY)
    rows, per_frame = [], []
    no_filter = ["--min-cells", "1", "--min-extent", "0", "--min-width", "0"]
    with tempfile.TemporaryDirectory() as tmp, rosbag.Bag(a.maps) as bag:
        for _, msg, _ in bag.read_messages(topics=["/octomap_full"]):
            f = frame_of(msg.header.stamp.to_sec())
            if f not in window:
                continue
            body = msg.data if isinstance(msg.data, bytes) else array.array("b", msg.data).tobytes()  # int8[]
            # The box shrunk by half a leaf: the shelf it stands on is not the box.
            inner = ([v + 0.5 * msg.resolution for v in lo], [v - 0.5 * msg.resolution for v in hi])
            occupied = sum(1 for _, _, v in leaves_in_box(body, msg.resolution, *inner) if v >= occ_min)
            ot = os.path.join(tmp, "target.ot")
            write_ot(ot, body, msg.resolution)
            raw = on_object(detect(a.model, ot, no_filter + a.detect_arg, tmp), lo, hi)
            kept_all = detect(a.model, ot, a.detect_arg, tmp)
            kept = on_object(kept_all, lo, hi)
            per_frame.append(Cycle(stamp_s=msg.header.stamp.to_sec(), frame_id="world",
                                   detections=[detection(c) for c in kept_all]))
            lc = live.get(f)
            live_txt = "-" if lc is None else describe(
                sorted([{"kind": d.kind, "min": d.min, "max": d.max, "cells": d.cell_count}
                        for d in lc.detections if d.kind == "exceeding" and overlaps(d.min, d.max, lo, hi)],
                       key=lambda c: -c["cells"])) if lc.detections else "no cluster"
            rows.append("| %d | %d | %d | %s | %s | %s |" % (f, f - first, pixels[f], occupied, describe(raw),
                                                          describe(kept)) + " %s |" % live_txt)
    ideal = report_stamp(per_frame, a.wm_model, lo, hi)
    real = report_stamp(live_cycles, a.wm_model, lo, hi)
    text = [
        "## Where the added object's latency goes (%s, first view frame %d)" % (a.object, first),
        "",
        "Written by `bench/live/stages.py`. Per frame: pixels on the object (noise-free ray cast); occupied"
        " leaves (p >= %.1f) of the builder's map inside its box (shrunk by half a leaf); the detect CLI"
        " on (model, that map):"
        " the biggest exceeding cluster over the box with the size filter off, then with the live"
        " filter (min_cells 10, min_extent 0.05 m, min_width 0.04 m; not the node's model-evidence test):"
        " cells and its two largest sides"
        " (+n: more clusters over the box); the live detector's cycle on that frame's map (- : none"
        " ran on it)." % OCCUPIED_MIN_PROBABILITY,
        "",
        "| frame | +frames | pixels | occupied leaves | cluster, filter off | cluster, filter on | live cycle |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ] + rows + [
        "",
        "Bridge (defaults) report: on one detector cycle per map, frame %s; on the live cycles, frame %s." % (
            "-" if ideal is None else frame_of(ideal), "-" if real is None else frame_of(real)),
        "",
    ]
    with open(a.out, "w") as f:
        f.write("\n".join(text))
    print("\n".join(text))
    return 0


if __name__ == "__main__":
    sys.exit(main())
