#!/usr/bin/env python3
"""Latency and flicker figures of a recorded live pass -> markdown.

Usage: report.py --view-added A.json --view-removed R.json --record live.json --added-id ID
       --added-center x,y,z --removed-id ID --settings "text" --out live.md
A change is reported by the first "detected" update that names it: the removed object by its
attribution's object_id, the added one as an exceeding update within --match-m of its centre.
Delay = index of the last frame played when the update arrived - index of the first-view frame.
--walker-bounds x0,y0,z0,x1,y1,z1: the space a walking person swept (bench/live/add_walker.py);
every "detected" update with its centre within --walker-margin-m of it is the person's (target 0).
--title: the section heading (several passes in one file).
"""
import argparse
import bisect
import json
import math
import sys

TARGETS = {"removed": 5, "added": 3}


def percentile(values, q):
    if not values:
        return float("nan")
    s = sorted(values)
    return s[min(len(s) - 1, int(math.ceil(q / 100.0 * len(s))) - 1)]


def frame_at(stamps, t):
    return bisect.bisect_right(stamps, t + 1e-6) - 1


def find(updates, predicate):
    for u in updates:
        if u["doc"].get("event") == "detected" and predicate(u["doc"]):
            return u
    return None


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("--view-added", "--view-removed", "--record", "--added-id", "--removed-id", "--out"):
        p.add_argument(name, required=True)
    p.add_argument("--added-center", required=True)
    p.add_argument("--match-m", type=float, default=0.3)
    p.add_argument("--settings", default="")
    p.add_argument("--rate-hz", type=float, default=0.0, help="detector max rate (cycle budget 1/rate)")
    p.add_argument("--load", default="", help="load averages during the pass (the machine is shared)")
    p.add_argument("--title", default="Live pass: first view to World Model update")
    p.add_argument("--walker-bounds", default="", help="x0,y0,z0,x1,y1,z1 [m] swept by a walking person")
    p.add_argument("--walker-margin-m", type=float, default=0.1)
    a = p.parse_args()
    added, removed = json.load(open(a.view_added)), json.load(open(a.view_removed))
    rec = json.load(open(a.record))
    stamps = added["frame_stamps_s"]
    centre = [float(v) for v in a.added_center.split(",")]
    updates = rec["updates"]
    found = {
        "removed": (removed["objects"][a.removed_id],
                    find(updates, lambda d: d["kind"] == "missing"
                         and (d.get("attribution") or {}).get("object_id") == a.removed_id)),
        "added": (added["objects"][a.added_id],
                  find(updates, lambda d: d["kind"] == "exceeding" and math.dist(d["center"], centre) <= a.match_m)),
    }
    rows, holds = [], True
    for what, (view, update) in found.items():
        report = frame_at(stamps, update["received_s"]) if update else None
        delay = None if report is None or view["frame"] is None else report - view["frame"]
        ok = delay is not None and delay <= TARGETS[what]
        holds &= ok
        rows.append("| %s (%s) | %s | %s | %s | <= %d | %s |" % (
            what, a.removed_id if what == "removed" else a.added_id, view["frame"], report,
            "-" if delay is None else delay, TARGETS[what], "yes" if ok else "**no**"))
    detected = [u for u in updates if u["doc"].get("event") == "detected"]
    cleared = [u for u in updates if u["doc"].get("event") == "cleared"]
    cycles = [c["cycle_s"] for c in rec["cycles"]]
    inputs = rec.get("inputs_s", [])
    walker_lines = []
    if a.walker_bounds:
        b = [float(v) for v in a.walker_bounds.split(",")]
        m = a.walker_margin_m
        inside = [u for u in detected if all(b[i] - m <= u["doc"]["center"][i] <= b[3 + i] + m for i in range(3))]
        holds &= not inside
        walker_lines = [
            "Walking person (1.2 m/s through the aisle, swept space %s m): **%d** World Model updates within "
            "%.2f m of it (target 0)%s." % (
                a.walker_bounds, len(inside), m, ": " + "; ".join(u["doc"].get("text", "") for u in inside) if inside else ""),
            "",
        ]
    lines = [
        "# " + a.title,
        "",
        "Written by `bench/run_live.sh` (`make bench`). " + a.settings,
        "",
        "| change | first-view frame | report frame | frames late | target | holds |",
        "| --- | --- | --- | --- | --- | --- |",
    ] + rows + [
        "",
        "First view: the first frame with >= %d pixels on the object (noise-free ray cast; for the "
        "removed box, the same pass in the scene before the change). Report frame: the last frame "
        "played when the update arrived (simulated time)." % added["min_pixels"],
        "",
    ] + walker_lines + [
        "World Model updates: %d detected, %d cleared (the pass has 2 real changes):" % (len(detected), len(cleared)),
        "",
    ] + ["- frame %d, #%s %s: %s" % (frame_at(stamps, u["received_s"]), u["doc"].get("seq"), u["doc"]["event"],
                                      u["doc"].get("text", "")) for u in updates if u["doc"].get("type") == "inconsistency"] + [
        "",
        "Detector cycles: %d, p50 %.1f ms, p99 %.1f ms, max %.1f ms%s." % (
            len(cycles), 1e3 * percentile(cycles, 50), 1e3 * percentile(cycles, 99),
            1e3 * max(cycles) if cycles else float("nan"),
            ", budget 1/rate %.0f ms" % (1e3 / a.rate_hz) if a.rate_hz > 0 else ""),
        "",
    ] + ([
        "Target map per cycle (decoding full maps, or applying deltas with `~target_deltas`; "
        "`~input_time_s`): p50 %.1f ms, p99 %.1f ms, max %.1f ms; with the comparison: p50 %.1f ms, p99 %.1f ms." % (
            1e3 * percentile(inputs, 50), 1e3 * percentile(inputs, 99), 1e3 * max(inputs),
            1e3 * percentile([i + c for i, c in zip(inputs, cycles)], 50),
            1e3 * percentile([i + c for i, c in zip(inputs, cycles)], 99)),
        "",
    ] if inputs else []) + ([
        "Load average (1, 5, 15 min; 2 shared cores): %s." % a.load, "",
    ] if a.load else [])
    with open(a.out, "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))
    # A target missed is a figure in the table, not a failed benchmark run.
    print("targets %s" % ("hold" if holds else "NOT all held"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
