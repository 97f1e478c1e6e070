#!/usr/bin/env python3
"""Where the errors of one data set come from: per pair, every FP cluster and every FN object
of the default parameters, placed relative to the truth objects and the rack parts.

    DEVEL=/tmp/ws_me/devel eval/run_eval.sh ...   # once, so the recordings are cached, then
    source /tmp/ws_me/devel/setup.bash && /usr/bin/python3 eval/analyse_errors.py [--set repro]

Categories of an FP cluster (first that applies): `piece` (centre inside an already matched
change's grown box: a change reported in two pieces), `near-change` (within 0.15 m of a change
box: a change merged with noise or shifted), `post` / `shelf` / `slope` (nearest rack part within
0.1 m), `unmoving` (within 0.1 m of an unmoving box), `other`. Prints a table per pair and the
counts per category; reads the detection cache, runs only what is not cached.
"""
import argparse
import collections
import os
import sys

import numpy as np

EVAL_DIR = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, EVAL_DIR)

from scd_common.boxes import Box  # noqa: E402
from scd_eval import bench, datasets, grid  # noqa: E402
from scd_eval.scoring import counted_clusters, score_class  # noqa: E402
from scd_eval.tools import Pipeline  # noqa: E402

NEAR_CHANGE_M = 0.15
NEAR_PART_M = 0.10


def rack_parts(scene_path):
    """[(part name, Box)] world AABBs of the fixtures' primitives of a scene."""
    from scenario_sim.scene import corners, load_scene
    parts = []
    for obj in load_scene(scene_path).objects:
        if obj.type != "rack":
            continue
        for prim in obj.primitives:
            c = corners(prim)
            parts.append((f"{obj.id}/{prim.part}", Box(c.min(axis=0), c.max(axis=0))))
    return parts


def nearest(point, boxes):
    """(name, distance) of the nearest of [(name, Box)], or ('-', inf)."""
    best = ("-", float("inf"))
    for name, box in boxes:
        d = box.distance_to(point)
        if d < best[1]:
            best = (name, d)
    return best


def categorise(det, changes, matched_boxes, unmoving, parts, margin):
    """(category, detail) of an FP cluster."""
    for box in matched_boxes:
        if box.contains(det.center, margin):
            return "piece", box.id
    name, d = nearest(det.center, [(b.id, b) for b in changes])
    if d <= NEAR_CHANGE_M:
        return "near-change", f"{name} {d * 100:.0f} cm"
    part, dp = nearest(det.center, parts)
    if dp <= NEAR_PART_M:
        kind = part.split("/")[-1].split("_")[0]
        return kind, f"{part} {dp * 100:.0f} cm"
    ub, du = nearest(det.center, [(b.id, b) for b in unmoving])
    if du <= NEAR_PART_M:
        return "unmoving", f"{ub} {du * 100:.0f} cm"
    return "other", f"{part} {dp * 100:.0f} cm"


def registration_line(pipe, ds, recs, r):
    """The detector's target-to-model registration estimate of a pair, if it reports one."""
    import json
    path = pipe.detect(recs[r.model].octree, recs[r.target].octree, {}, ds.searchable or None)
    with open(path) as f:
        g = json.load(f).get("registration")
    if not g:
        return "  registration: not reported"
    return (f"  registration {'applied' if g['applied'] else 'not applied'}: t "
            f"{fmt(np.multiply(g['translation'], 100))} cm, rpy "
            f"{fmt(np.degrees(g['rpy']))} deg, {g['pairs']} pairs, rms "
            f"{g['rms_before']*100:.1f} -> {g['rms_after']*100:.1f} cm {g['note']}")


def quantised_center(box, res):
    """The extent centre a perfect octree of leaf `res` would give for `box`: x, y the middle of
    the voxels it touches, z the middle of the centres of the voxels holding its bottom (the
    support) and its top; a face on a voxel face counts in the voxel above it."""
    lo = [np.floor(box.min[i] / res + 1e-6) * res for i in range(2)]
    hi = [(np.floor(box.max[i] / res - 1e-6) + 1) * res for i in range(2)]
    z = [(np.floor(v / res + 1e-6) + 0.5) * res for v in (box.min[2], box.max[2])]
    return np.array([0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (z[0] + z[1])])


def fmt(v):
    return "(" + ", ".join(f"{x:.2f}" for x in v) + ")"


def analyse(ds, pipe, label, verbose):
    ds.with_grid = False
    ds.with_prototype = False
    steps = bench
    if ds.name.startswith("real/"):
        from scd_eval import real_bench as steps
    recs = steps.record(pipe, ds, lambda _: None)
    results = steps.detect_pairs(pipe, ds, recs, lambda _: None)
    margin = bench.margin_m(recs)
    import yaml
    for name, rec in sorted(recs.items()):
        if not rec.truth:
            continue
        with open(rec.truth) as f:
            cal = yaml.safe_load(f).get("calibration_error", {})
        print(f"recording {name}: calibration error t {cal.get('translation_m')} "
              f"rpy_deg {cal.get('rpy_deg')}")
    totals = {k: [] for k in ("exceeding", "missing")}
    counts = collections.Counter()
    fn_counts = collections.Counter()
    for r in results:
        simulated = ds.name.startswith(("repro", "second"))
        parts = rack_parts(ds.scenes[r.target]) if simulated else []
        lines = [registration_line(pipe, ds, recs, r)]
        for kind in ("exceeding", "missing"):
            changes = r.truth.changes(kind)
            clusters = counted_clusters(changes, [d for d in r.detections[label] if d.kind == kind],
                                        margin, getattr(r.truth, "ambiguous", ()))
            score = score_class(changes, r.truth.unmoving, clusters, margin)
            totals[kind].append(score)
            used = {m.cluster_index for m in score.matches}
            matched_ids = {m.box_id for m in score.matches}
            matched_boxes = [b for b in changes if b.id in matched_ids]
            for m in score.matches:
                c = clusters[m.cluster_index]
                box = [b for b in changes if b.id == m.box_id][0]
                lines.append(f"  TP {kind:9s} {m.box_id:8s} centre - box centre "
                             f"{fmt(np.subtract(c.center, box.center) * 100)} cm, bounds "
                             f"{fmt(c.min)}-{fmt(c.max)} box {fmt(box.min)}-{fmt(box.max)}")
                q = quantised_center(box, margin) - box.center
                lines.append(f"  TP {kind:9s} {m.box_id:8s} perfect-octree centre - box centre "
                             f"{fmt(q * 100)} cm ({np.linalg.norm(q) * 100:.1f} cm)")
                lines.append(f"  TP {kind:9s} {m.box_id:8s} centre err {m.center_error_m*100:4.1f}"
                             f" cm, bounds-centre err {m.bounds_center_error_m*100:4.1f} cm,"
                             f" {c.cell_count} cells, extent {fmt(np.subtract(c.max, c.min))}")
            for i, c in enumerate(clusters):
                if i in used:
                    continue
                cat, detail = categorise(c, changes, matched_boxes, r.truth.unmoving, parts,
                                         margin)
                counts[(kind, cat)] += 1
                lines.append(f"  FP {kind:9s} {cat:11s} {detail:22s} centre {fmt(c.center)} "
                             f"vol {c.volume_m3*1e3:.2f} l, {c.cell_count} cells, extent "
                             f"{fmt(np.subtract(c.max, c.min))}")
            for b in changes:
                if b.id in matched_ids:
                    continue
                near = sorted(((b.distance_to(c.center), c) for c in clusters),
                              key=lambda t: t[0])
                why = "no cluster"
                if near:
                    d, c = near[0]
                    why = (f"nearest cluster centre {d*100:.0f} cm outside, centre {fmt(c.center)}"
                           f" extent {fmt(np.subtract(c.max, c.min))}, {c.cell_count} cells")
                    fn_counts[(kind, "outside" if d < 0.3 else "far")] += 1
                else:
                    fn_counts[(kind, "none")] += 1
                lines.append(f"  FN {kind:9s} {b.id:8s} box {fmt(b.min)}-{fmt(b.max)}: {why}")
        bad = [ln for ln in lines[1:] if not ln.startswith("  TP")]
        if verbose or bad:
            print(f"pair {r.model} -> {r.target}:")
            print("\n".join(lines if verbose else lines[:1] + bad))
    from scd_eval.scoring import total
    print()
    for kind, scores in totals.items():
        d = total(scores).as_dict()
        print(f"{kind:9s} TP {d['tp']} FP {d['fp']} TN {d['tn']} FN {d['fn']} TPR "
              f"{100 * (d['tpr'] or 0):.1f} % FPR {100 * (d['fpr'] or 0):.1f} % centre err median "
              f"{100 * (d['center_error_median_m'] or 0):.1f} cm, bounds-centre "
              f"{100 * (d['bounds_center_error_median_m'] or 0):.1f} cm")
    print("\nFP by category:")
    for (kind, cat), n in sorted(counts.items()):
        print(f"  {kind:9s} {cat:12s} {n}")
    print("FN by reason:")
    for (kind, why), n in sorted(fn_counts.items()):
        print(f"  {kind:9s} {why:12s} {n}")


def use_private_detect(pipe, exe, extra):
    """Make pipe run `exe` (with its own build's libraries first) for detect, extra flags added."""
    from scd_eval import tools
    lib = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(exe))), "lib")
    libs = sorted(os.path.join(lib, f) for f in os.listdir(lib) if f.endswith(".so"))
    ident = tools.tree_hash([exe] + libs) + " ".join(extra)
    wrapper = os.path.join(args_tmp(), "detect")
    with open(wrapper, "w") as f:
        flags = " ".join(extra)
        f.write(f'#!/bin/sh\nLD_LIBRARY_PATH={lib}:$LD_LIBRARY_PATH exec {exe} "$@" {flags}\n')
    os.chmod(wrapper, 0o755)
    original = pipe._tool

    def tool(package, name):
        if name == "detect":
            return wrapper, ident
        return original(package, name)

    pipe._tool = tool


def args_tmp():
    import tempfile
    return tempfile.mkdtemp(prefix="analyse_errors_")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--set", default="repro",
                   choices=("repro", "ideal", "layout3", "aisle", "aisle-regions", "noise-x2",
                            "mosd", "mosd_stacked"))
    p.add_argument("--frames", type=int, default=60)
    p.add_argument("--cache", default=os.path.join(EVAL_DIR, "cache"))
    p.add_argument("-v", "--verbose", action="store_true", help="also list the TPs")
    p.add_argument("--detect", help="detect executable to use instead of the sourced one "
                   "(e.g. a private build's; the octrees stay those of the sourced build_octree)")
    p.add_argument("--detect-args", default="", help="extra detect flags, space separated")
    args = p.parse_args(argv)
    if args.set == "repro":
        ds = datasets.repro(args.frames, "vga")
    elif args.set in ("mosd", "mosd_stacked"):
        ds = datasets.real(args.set)
    elif args.set == "ideal":
        ds = datasets.repro_ideal(args.frames, "vga")
    else:
        ds = [d for d in datasets.second(args.frames, "vga") if d.name.endswith(args.set)][0]
    pipe = Pipeline(args.cache)
    if args.detect:
        use_private_detect(pipe, os.path.abspath(args.detect), args.detect_args.split())
    analyse(ds, pipe, grid.DEFAULT, args.verbose)
    return 0


if __name__ == "__main__":
    sys.exit(main())
