#!/usr/bin/env python3
"""The evaluation bench (issue 5): reproduction of the dissertation's test bench and beyond.

Writes eval/results/{eval.md, summary.json, roc_*.png, pair_*.png}. Every step is cached in
eval/cache/ by content hash, so a rerun after a detector change only reruns detect.
Needs the workspace built and devel/setup.bash sourced (run it through eval/run_eval.sh).
"""
import argparse
import os
import sys
import time

EVAL_DIR = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, EVAL_DIR)

from scd_eval import bench, datasets, grid, plots, report, table7  # noqa: E402
from scd_eval.scoring import RULES  # noqa: E402
from scd_eval.tools import Pipeline, ToolError, write_json  # noqa: E402


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sets", default="real,repro,second",
                   help="comma list of: real (every real set under the shared data root), repro, "
                        "second (default: all three)")
    p.add_argument("--frames", type=int, default=60, help="rendered frames per recording")
    p.add_argument("--resolution", choices=("qvga", "vga"), default="vga")
    p.add_argument("--no-grid", action="store_true", help="default parameters only")
    p.add_argument("--cache", default=os.path.join(EVAL_DIR, "cache"))
    p.add_argument("--results", default=os.path.join(EVAL_DIR, "results"))
    p.add_argument("--detect", help="detect executable to use instead of the sourced one, on the "
                   "octrees of the sourced build_octree (a build whose libscd_core differs would "
                   "otherwise rebuild every octree: build_octree links it)")
    p.add_argument("--detect-args", default="", help="extra detect flags, space separated")
    return p.parse_args(argv)


def progress(total):
    """A progress display (scd_common.progress: a bar on a terminal, plain lines in a log) and
    its tick(description) callback."""
    from scd_common.progress import progress as make_progress
    bar = make_progress(total, "run_eval", unit="step")

    def tick(what):
        bar.set_description(what[:60])
        bar.update(1)

    return bar, tick


def run_set(pipe, ds, tick):
    """(recordings, pair results, scores, margin) of one data set."""
    steps = bench
    if ds.name.startswith("real/"):
        from scd_eval import real_bench as steps
    recs = steps.record(pipe, ds, tick)
    results = steps.detect_pairs(pipe, ds, recs, tick)
    margin = bench.margin_m(recs)
    scores = {rule: bench.score_results(results, margin, rule) for rule in RULES}
    return recs, results, scores, margin


def write_set_report(out, ds, results, by_rule, margin, lines):
    """Markdown sections, ROC PNGs and the pair picture of one data set."""
    tag = ds.name
    stem = tag.replace("/", "_")
    scores = by_rule["one-to-one"]
    profile = f"`--profile {ds.profile}`" if ds.profile else "the detector's defaults"
    lines += [f"## {tag}", "",
              f"{len(ds.scenes)} recordings ({ds.trajectory}, {ds.frames} frames, "
              f"{ds.resolution.upper()}), {len(ds.pairs)} ordered pairs; matching margin "
              f"(one voxel) {margin:g} m; parameters: {profile}.", ""]
    for rule in RULES:
        lines += [f"### Default parameters, {rule} rule", "", report.headline_table(by_rule[rule]), ""]
    touching = report.touching_line(report.touching_groups(results))
    if touching:
        lines += [touching, ""]
    lines += ["### Volume of matched boxes (one-to-one)", "", report.volume_table(scores), ""]
    if ds.with_grid and ds.grid_kind == "real":
        for kind in report.CLASSES:
            png = f"roc_{stem}_{kind}.png"
            plots.roc_real(by_rule, kind, os.path.join(out, png), f"{tag}: {kind} (ROC)")
            lines += [f"### Grid (tolerance x min cells), {kind}", "",
                      report.real_grid_table(by_rule, kind), "", f"![ROC {kind}]({png})", ""]
    elif ds.with_grid:
        for kind in report.CLASSES:
            png = f"roc_{stem}_{kind}.png"
            plots.roc(scores, kind, os.path.join(out, png), f"{tag}: {kind} (ROC)")
            lines += [f"### Grid (Table 9), {kind}", "", report.grid_table(scores, kind), "",
                      f"![ROC {kind}]({png})", ""]
    t7 = table7.TABLE_7 if tag == "reproduction" else None
    if ds.per_pair_table:
        lines += ["### Per pair (default parameters)", "",
                  report.pair_table(bench.per_pair_scores(results, margin), t7), ""]
    if results:
        pick = results[0]   # the first pair (reproduction: 1 -> 2, the CI miniature's pair)
        png = f"pair_{stem}.png"
        plots.pair_view(pick.truth, pick.detections[grid.DEFAULT], os.path.join(out, png),
                        f"{tag}: {pick.model} → {pick.target}, default parameters")
        lines += [f"![pair {pick.model} → {pick.target}]({png})", ""]


def main(argv=None):
    args = parse_args(argv)
    sets, missing_note = [], []
    for name in args.sets.split(","):
        if name == "repro":
            sets.append(datasets.repro(args.frames, args.resolution))
            sets.append(datasets.repro_ideal(args.frames, args.resolution))
        elif name == "second":
            sets += datasets.second(args.frames, args.resolution)
        elif name in ("real", "mosd"):
            from scd_eval.real_bench import REAL_DATA_DIR
            found = datasets.real_sets()
            if not found:
                # Real data lives outside the repo: say so loudly, run the rest.
                print(f"run_eval: WARNING: no real captures under {REAL_DATA_DIR} (set "
                      "REAL_DATA_DIR): the real-data sets are left out of this run", file=sys.stderr)
                missing_note.append(f"Real data left out: no captures under {REAL_DATA_DIR}.")
                continue
            sets += found
        else:
            print(f"run_eval: unknown set {name!r}", file=sys.stderr)
            return 2
    for ds in sets:
        ds.with_grid = ds.with_grid and not args.no_grid
    pipe = Pipeline(args.cache)
    if args.detect:
        from analyse_errors import use_private_detect
        use_private_detect(pipe, os.path.abspath(args.detect), args.detect_args.split())
    os.makedirs(args.results, exist_ok=True)
    bar, tick = progress(sum(ds.steps() for ds in sets))
    start = time.monotonic()
    lines = ["# Evaluation results", "", "Generated by `eval/run_eval.sh`; how to read them: "
             "eval/README.md.", ""] + [f"**{n}**\n" for n in missing_note]
    summary, targets = {}, []
    try:
        for ds in sets:
            _, results, scores, margin = run_set(pipe, ds, tick)
            write_set_report(args.results, ds, results, scores, margin, lines)
            summary[ds.name] = report.summary_entry(scores, margin, ds.profile,
                                                    report.touching_groups(results))
            targets.append((ds.name, scores))
    except (ToolError, OSError) as e:
        bar.close()
        print(f"run_eval: {e}", file=sys.stderr)
        return 1
    bar.close()
    check = report.targets_table(targets)
    lines[4:4] = ["## Targets (issue 14), default parameters", "",
                  "Simulated sets: the detector's defaults (profile robot). Real sets: one static "
                  "camera pose, so profile fixed-camera (eval/README.md, Profiles).", "", check, ""]
    print(check)
    with open(os.path.join(args.results, "eval.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    write_json(os.path.join(args.results, "summary.json"), summary)
    print(f"run_eval: done in {time.monotonic() - start:.0f} s -> {args.results}/eval.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
