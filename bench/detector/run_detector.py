"""Runs the detector benchmark through the `detect` CLI and writes bench/results/detector.md."""
import json
import os
import platform
import resource
import shutil
import subprocess
import sys
import tempfile

SIZES = [1, 4, 16, 64, 256, 1024]
# 1024 racks need ~5 GiB while their trees are generated and a few minutes in all: SCD_BENCH_MAX_RACKS=256 skips them.
MAX_RACKS = int(os.environ.get("SCD_BENCH_MAX_RACKS", "1024"))
ONE_BOX_SIZES = [64, 1024]  # the 1-box-change case: one box removed, the whole map compared again
RACK_FACE_M2 = 1.2 * 2.0    # aisle-side face of one rack
RESOLUTION_M = 0.02
FAST_REPEAT = 7  # the trees are loaded once per run, so repeats cost cycles only (0.6 s at 1024 racks)
THESIS_BUDGET_S = 60.0  # skip thesis where one run is predicted to take longer
GEB079 = "/usr/share/doc/liboctomap-dev/examples/data/geb079.bt"
RESULTS = os.path.join("bench", "results", "detector.md")


def find_binary(name):
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        path = os.path.join(prefix, "lib", "scd_core", name)
        if prefix and os.access(path, os.X_OK):
            return path
    sys.exit("run_detector: %s not found in CMAKE_PREFIX_PATH (build, then source devel/setup.bash)" % name)


def run_measured(args):
    """Runs a command in a fresh child and returns its peak RSS [MiB] (ru_maxrss of that child)."""
    probe = ("import resource, subprocess, sys; r = subprocess.run(sys.argv[1:]); "
             "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss); sys.exit(r.returncode)")
    out = subprocess.run([sys.executable, "-c", probe] + args, capture_output=True, text=True, check=True)
    return int(out.stdout.strip().splitlines()[-1]) / 1024.0


def detect(model, target, algorithm, repeat, json_path, extra=()):
    rss = run_measured([find_binary("detect"), "--model", model, "--target", target, "--algorithm", algorithm,
                        "--repeat", str(repeat), "--json", json_path] + list(extra))
    with open(json_path) as f:
        report = json.load(f)
    return report, rss


def inside(cluster, change, slack):
    return all(change["min"][i] - slack <= cluster["min"][i] and cluster["max"][i] <= change["max"][i] + slack
               for i in range(3))


def match(report, changes, slack):
    """(changes found, clusters that lie inside a change of their kind, clusters)."""
    clusters = report["clusters"]
    explained = [c for c in clusters if any(c["kind"] == ch["kind"] and inside(c, ch, slack) for ch in changes)]
    found = [ch for ch in changes if any(c["kind"] == ch["kind"] and inside(c, ch, slack) for c in clusters)]
    return len(found), len(explained), len(clusters)


def scenes(workdir, n, one_box=False):
    out = os.path.join(workdir, "racks_%d%s" % (n, "_one" if one_box else ""))
    os.makedirs(out, exist_ok=True)
    subprocess.run([find_binary("scd_bench_scenes"), "racks", str(n), str(RESOLUTION_M), out] + (["one"] if one_box else []),
                   check=True, capture_output=True)
    with open(os.path.join(out, "changes.json")) as f:
        changes = json.load(f)
    with open(os.path.join(out, "stats.json")) as f:
        return out, changes, json.load(f)


def bench_racks(workdir):
    rows, thesis_prev = [], None
    for n in [s for s in SIZES if s <= MAX_RACKS]:
        print("run_detector: %d racks: generating" % n, flush=True)
        out, changes, stats = scenes(workdir, n)
        model, target = os.path.join(out, "model.bt"), os.path.join(out, "target.bt")
        print("run_detector: %d racks: fast x%d" % (n, FAST_REPEAT), flush=True)
        fast, fast_rss = detect(model, target, "fast", FAST_REPEAT, os.path.join(out, "fast.json"))
        # The cycle's CPU time (all threads) beside its wall time: the machine is shared, and only the
        # CPU time is free of what other jobs take; the 1-min load says how much that was.
        row = {"racks": n, "fast_s": fast["timing"]["median_total_s"], "fast_rss": fast_rss, "stats": stats,
               "fast_cpu_s": fast["timing"]["median_cpu_s"], "load_1min": os.getloadavg()[0],
               "load_s": fast["timing"]["load_s"], "size_mb": os.path.getsize(model) / 1e6,
               "match": match(fast, changes, RESOLUTION_M)}
        # The same comparison on liboctomap's own trees, once: its memory beside ours, and the same clusters.
        print("run_detector: %d racks: fast on liboctomap trees" % n, flush=True)
        octo, octo_rss = detect(model, target, "fast", 1, os.path.join(out, "octomap.json"), ["--trees", "octomap"])
        row.update(octomap_rss=octo_rss, octomap_s=octo["timing"]["median_total_s"],
                   octomap_load_s=octo["timing"]["load_s"], octomap_same=octo["clusters"] == fast["clusters"])
        predicted = None if thesis_prev is None else thesis_prev[1] * (n / thesis_prev[0]) ** 2
        if predicted is None or predicted <= THESIS_BUDGET_S:
            print("run_detector: %d racks: thesis" % n, flush=True)
            thesis, thesis_rss = detect(model, target, "thesis", 3 if n == 1 else 1, os.path.join(out, "thesis.json"))
            row.update(thesis_s=thesis["timing"]["median_total_s"], thesis_rss=thesis_rss,
                       same=thesis["clusters"] == fast["clusters"])
            thesis_prev = (n, row["thesis_s"])
        else:
            row.update(thesis_predicted_s=predicted)
        rows.append(row)
        shutil.rmtree(out)  # 1024 racks: ~30 MB of trees per size
    return rows


def incremental_cycle(out, change, repeat):
    """The incremental cycle of the live detector on the pair (scd_bench_incremental): the map before the
    change compared, then only the changed box (grown to the leaves straddling it, as the builder sends it)."""
    args = [find_binary("scd_bench_incremental"), os.path.join(out, "model.bt"), os.path.join(out, "target.bt")]
    args += ["%.6f" % v for v in change["min"] + change["max"]] + [str(repeat)]
    return json.loads(subprocess.run(args, capture_output=True, text=True, check=True).stdout)


def bench_one_box(workdir):
    """The 1-box-change case: one box removed; the whole map compared again, and the incremental cycle."""
    rows = []
    for n in [s for s in ONE_BOX_SIZES if s <= MAX_RACKS]:
        print("run_detector: %d racks, one box removed: generating" % n, flush=True)
        out, changes, _ = scenes(workdir, n, one_box=True)
        fast, rss = detect(os.path.join(out, "model.bt"), os.path.join(out, "target.bt"), "fast", FAST_REPEAT,
                           os.path.join(out, "fast.json"))
        print("run_detector: %d racks, one box removed: incremental cycle" % n, flush=True)
        inc = incremental_cycle(out, changes[0], FAST_REPEAT)
        rows.append({"racks": n, "fast_s": fast["timing"]["median_total_s"], "rss": rss,
                     "match": match(fast, changes, RESOLUTION_M), "changes": len(changes), "incremental": inc})
        shutil.rmtree(out)
    return rows


def bench_real_map(workdir):
    out = os.path.join(workdir, "geb079")
    os.makedirs(out, exist_ok=True)
    print("run_detector: geb079: placing 3 boxes and clearing one area", flush=True)
    subprocess.run([find_binary("scd_bench_scenes"), "map", GEB079, out], check=True, capture_output=True)
    with open(os.path.join(out, "changes.json")) as f:
        changes = json.load(f)
    # SPEC semantics: the cleared "wall" is the front voxel layer of a thicker wall, which the
    # default 1-voxel (8 cm here) tolerance absorbs on purpose (it looks like a 1-voxel shift).
    report, rss = detect(os.path.join(out, "model.bt"), os.path.join(out, "target.bt"), "fast", FAST_REPEAT,
                         os.path.join(out, "fast.json"), ["--semantics", "spec"])
    return {"changes": changes, "report": report, "rss": rss, "match": match(report, changes, report["resolution"])}


def growth(rows, key="fast_s"):
    steps = []
    for a, b in zip(rows, rows[1:]):
        doublings = (b["racks"] // a["racks"]).bit_length() - 1
        steps.append((b[key] / a[key]) ** (1.0 / doublings))
    return steps


def memory_section(rows):
    lines = ["", "## Memory per m^2 of rack face", "",
             "Rack face = the aisle side of each rack, 1.2 x 2.0 m. One tree: liboctomap = `OcTree::memoryUsage()` of "
             "the model tree (its own count: 16 bytes a node, 64 per inner node; the heap takes ~1.7x that in malloc "
             "chunks), ours = `CompactOcTree::memoryUsage()` of the same tree (9 bytes a node: what `detect` holds, "
             "`--trees compact`, the default); .bt = the model's file. Whole `detect` process (model and target loaded, "
             "plus the comparison): peak RSS with liboctomap's trees (`--trees octomap`, one run: its cycle is one run, "
             "ours the median above) and with ours; the clusters of both are compared.", "",
             "| racks | rack face [m^2] | tree nodes | liboctomap tree [MiB] | liboctomap [KiB/m^2] | ours: compact tree "
             "[MiB] | ours [KiB/m^2] | .bt [KiB/m^2] | detect peak RSS, liboctomap trees [MiB] | detect peak RSS, ours "
             "[MiB] | ours, peak [KiB/m^2] | load both trees, liboctomap / ours [s] | fast cycle, liboctomap / ours [ms] "
             "| same clusters |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        face = row["stats"]["rack_face_m2"]
        mem = row["stats"]["memory_usage_bytes"]
        compact = row["stats"]["compact_bytes"]
        lines.append("| %d | %.0f | %d | %.0f | %.0f | %.0f | %.0f | %.1f | %.0f | %.0f | %.0f | %.1f / %.1f | %.1f / %.1f "
                     "| %s |" % (
            row["racks"], face, row["stats"]["nodes"], mem / 2 ** 20, mem / 1024 / face, compact / 2 ** 20,
            compact / 1024 / face, row["size_mb"] * 1e6 / 1024 / face, row["octomap_rss"], row["fast_rss"],
            row["fast_rss"] * 1024 / face, row["octomap_load_s"], row["load_s"], 1e3 * row["octomap_s"],
            1e3 * row["fast_s"], "yes" if row["octomap_same"] else "NO"))
    return lines


def one_box_section(one_box):
    lines = ["", "## 1-box change", "",
             "Target = model with one box removed. Full: `fast` (`detect`) compares the whole map again. Incremental: "
             "the live detector's cycle (`IncrementalDetector::update`, `scd_bench_incremental`, liboctomap trees, median "
             "of %d): the map before the change (the model) compared, then only the leaves near the changed box, grown "
             "to the leaves straddling it in both trees as the builder's `octomap_changes` sends it, and all "
             "inconsistent cells re-clustered; same clusters = identical to a full comparison of the pair on the same "
             "trees. Issue 13's target: a 1-box change on 1024 racks re-compared in <= 20 ms." % FAST_REPEAT, "",
             "| racks | full, fast median [ms] | incremental median [ms] | full / incremental | re-compared box [m] "
             "| same clusters | peak RSS of the full run [MiB] | changes found / clusters explained / clusters |",
             "|---|---|---|---|---|---|---|---|"]
    for row in one_box:
        inc = row["incremental"]
        box = " x ".join("%.2f" % (hi - lo) for lo, hi in zip(inc["box_min"], inc["box_max"]))
        lines.append("| %d | %.1f | %.2f | %.0fx | %s | %s | %.0f | %d / %d / %d |" % (
            row["racks"], 1e3 * row["fast_s"], 1e3 * inc["incremental_s"], row["fast_s"] / inc["incremental_s"], box,
            "yes" if inc["same"] and inc["incremental"] else "NO", row["rss"], *row["match"]))
    return lines


def markdown(rows, one_box, real):
    lines = ["# Detector benchmark", "",
             "Command: `bench/run_detector.sh` (from the workspace root, devel/setup.bash sourced; `make bench` runs it).",
             "Machine: %s, %d cores (shared with other jobs while measured), %s." % (
                 platform.processor() or platform.machine(), os.cpu_count(), platform.platform()),
             "Cycle = compare + cluster + volume filter, as timed inside `detect` (file loading excluded); "
             "median of %d runs for `fast`, of 3 (1 rack) or 1 run for `thesis`. Fast CPU = the same cycles' CPU time "
             "summed over `detect`'s 2 threads (what other jobs on the machine take from the wall time is not in it); "
             "load = 1-min load average right after the size's fast runs. Peak memory = peak RSS of the "
             "whole `detect` process (trees loaded + detection); `fast` holds the trees compact (`--trees compact`, "
             "the default), `thesis` as liboctomap trees." % FAST_REPEAT,
             "Detection parameters: the `detect` defaults (robust: tolerance_m 0.04, free_max_probability 0.45, "
             "occupied_min_probability 0.6, missing_ratio 0.05; see the package README).",
             "Scenes: N racks (1.2 x 0.6 x 2.0 m, uprights, 3 shelves, 6 boxes) in rows of 64 along aisles (2 m row pitch), 2 cm voxels, known "
             "free aisle + rack volume, built top-down and pruned; target = model with 3 boxes removed and 3 added.",
             "", "| racks | model .bt [MB] | fast median [ms] | thesis median [ms] | thesis / fast | fast peak RSS [MiB] "
             "| thesis peak RSS [MiB] | fast growth per doubling | fast CPU median [ms] | fast CPU growth per doubling "
             "| load | changes found / clusters explained / clusters |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    steps = [None] + growth(rows)
    cpu_steps = [None] + growth(rows, "fast_cpu_s")
    for row, step, cpu_step in zip(rows, steps, cpu_steps):
        if "thesis_s" in row:
            thesis = "%.1f" % (1e3 * row["thesis_s"])
            ratio = "%.0fx%s" % (row["thesis_s"] / row["fast_s"], "" if row["same"] else " (DIFFERENT clusters!)")
            thesis_rss = "%.0f" % row["thesis_rss"]
        else:
            thesis = "skipped (predicted %.0f s, quadratic)" % row["thesis_predicted_s"]
            ratio = "~%.0fx (predicted)" % (row["thesis_predicted_s"] / row["fast_s"])
            thesis_rss = "-"
        lines.append("| %d | %.2f | %.1f | %s | %s | %.0f | %s | %s | %.1f | %s | %.1f | %d / %d / %d |" % (
            row["racks"], row["size_mb"], 1e3 * row["fast_s"], thesis, ratio, row["fast_rss"], thesis_rss,
            "-" if step is None else "%.2fx" % step, 1e3 * row["fast_cpu_s"],
            "-" if cpu_step is None else "%.2fx" % cpu_step, row["load_1min"], *row["match"]))
    doublings = (rows[-1]["racks"] // rows[0]["racks"]).bit_length() - 1
    overall = (rows[-1]["fast_s"] / rows[0]["fast_s"]) ** (1.0 / max(doublings, 1))
    overall_cpu = (rows[-1]["fast_cpu_s"] / rows[0]["fast_cpu_s"]) ** (1.0 / max(doublings, 1))
    lines += ["", "Fast growth per doubling of map size, 1 -> %d racks overall: %.2fx (CPU time: %.2fx)." % (
        rows[-1]["racks"], overall, overall_cpu),
              "Targets (issue 3): 1 rack < 10 ms, 64 racks < 200 ms, fast >= 50x thesis at 16 racks, growth <= 2.2x. "
              "Issue 13: 64 racks <= 40 ms, 1024 racks <= 1 s with <= 2 GiB peak, growth per doubling <= 2.2x."]
    lines += memory_section(rows) + one_box_section(one_box)
    lines += ["", "## Real map: FR-079 corridor (geb079.bt, 8 cm)", ""]
    rep = real["report"]
    lines.append("Target = the map with 3 boxes of 0.48 m added in known free space and one 0.8 m area of wall cleared. "
                 "Run with `--semantics spec`: the cleared cells are the front voxel layer of a thicker wall, which "
                 "the default tolerance (rounded up to one 8 cm voxel) absorbs by design (it finds the 3 boxes only).")
    lines.append("")
    lines.append("| changes made | clusters found | changes found | clusters inside a change | fast median [ms] | peak RSS [MiB] |")
    lines.append("|---|---|---|---|---|---|")
    found, explained, total = real["match"]
    lines.append("| %d (3 exceeding, 1 missing) | %d (%d exceeding, %d missing) | %d | %d | %.1f | %.0f |" % (
        len(real["changes"]), total, rep["counts"]["exceeding"], rep["counts"]["missing"], found, explained,
        1e3 * rep["timing"]["median_total_s"], real["rss"]))
    lines.append("")
    lines.append("Exactly the changes found: %s." % ("yes" if found == len(real["changes"]) == explained == total else "NO"))
    lines += ["", "Load average at the end of the run (1/5/15 min): %.2f %.2f %.2f" % os.getloadavg()]
    return "\n".join(lines) + "\n"


def main():
    with tempfile.TemporaryDirectory(prefix="scd_bench_detector_") as workdir:
        rows = bench_racks(workdir)
        one_box = bench_one_box(workdir)
        real = bench_real_map(workdir)
    os.makedirs(os.path.dirname(RESULTS), exist_ok=True)
    text = markdown(rows, one_box, real)
    with open(RESULTS, "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
