"""Markdown tables and summary.json from scored results."""
import numpy as np

from . import grid

CLASSES = ("exceeding", "missing")


def pct(x):
    """'93.3 %' or '-' for None."""
    return "-" if x is None else f"{100.0 * x:.1f} %"


def cm(x):
    """'1.2 cm' or '-' for None."""
    return "-" if x is None else f"{100.0 * x:.1f} cm"


def _table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def volume_errors(score):
    """(median |V_cluster - V_box| / V_box, median V_cluster / V_box) of matched boxes."""
    if not score.matches:
        return None, None
    ratio = np.array([m.volume_m3 / m.box_volume_m3 for m in score.matches])
    return float(np.median(np.abs(ratio - 1.0))), float(np.median(ratio))


def headline_table(scores):
    """Default parameters (and the prototype), per class: counts, rates, centre errors."""
    rows = []
    for label, name in ((grid.DEFAULT, "detector (default config)"),
                        ("prototype", "prototype (PCL, §4.2)")):
        for kind in CLASSES:
            s = scores.get(label, {}).get(kind)
            if s is None:
                continue
            d = s.as_dict()
            rows.append([name, kind, s.tp, s.fp, s.tn, s.fn, pct(s.tpr), pct(s.fpr),
                         cm(d["center_error_median_m"]), cm(d["bounds_center_error_median_m"])])
    return _table(["", "class", "TP", "FP", "TN", "FN", "TPR", "FPR", "centre err. (median)",
                   "bounds-centre err. (median)"], rows)


def grid_table(scores, kind):
    """One class over the Table 9 grid."""
    rows = []
    for label, params in grid.table9():
        s = scores.get(label, {}).get(kind)
        if s is None:
            continue
        rows.append([f"{100 * params['exceeding_ratio']:g} %", f"{params['volume_threshold_m3']:g}",
                     s.tp, s.fp, s.tn, s.fn, pct(s.tpr), pct(s.fpr)])
    return _table(["ratio", "volume [m³]", "TP", "FP", "TN", "FN", "TPR", "FPR"], rows)


def volume_table(scores):
    """Volume error of matched boxes under the default parameters."""
    rows = []
    for kind in CLASSES:
        s = scores.get(grid.DEFAULT, {}).get(kind)
        if s is None:
            continue
        err, ratio = volume_errors(s)
        rows.append([kind, len(s.matches), pct(err),
                     "-" if ratio is None else f"{ratio:.2f}"])
    return _table(["class", "matched boxes", "median |V − V_box| / V_box",
                   "median V / V_box"], rows)


def pair_table(pairs, table7=None):
    """Per pair under the default parameters: truth counts, per-class TP/FP/FN, TN."""
    rows = []
    for m, t, sc in pairs:
        e, x = sc["exceeding"], sc["missing"]
        row = [f"{m} → {t}"]
        truth = (e.tp + e.fn, x.tp + x.fn)
        row.append(f"{truth[0]}, {truth[1]}")
        if table7 is not None:
            row.append(", ".join(str(v) for v in table7.get((m, t), ("?",))))
        row += [f"{e.tp}/{e.fp}/{e.fn}", f"{x.tp}/{x.fp}/{x.fn}", f"{e.tn}/{x.tn}"]
        rows.append(row)
    header = ["pair", "exc., mis. (ours)"] + (["Table 7 (exc., mis., unm.)"] if table7 else [])
    header += ["exceeding TP/FP/FN", "missing TP/FP/FN", "TN exc./mis."]
    return _table(header, rows)


def touching_groups(results):
    """{kind: (changed objects, groups of touching ones)} over a real set's pairs, or {} when the
    truth does not know which changes touch (the simulated sets)."""
    out = {}
    for kind in CLASSES:
        groups = [r.truth.change_groups.get(kind) for r in results
                  if getattr(r.truth, "change_groups", None)]
        if groups and None not in groups:
            out[kind] = (sum(len(r.truth.changes(kind)) for r in results), sum(groups))
    return out


def touching_line(groups):
    """The eval.md sentence of touching_groups (empty when unknown)."""
    if not groups:
        return ""
    parts = [f"{kind} {g} groups of {n} objects ({pct(g / n if n else None)})"
             for kind, (n, g) in groups.items()]
    return ("Touching changes (objects whose changed pixels lie within one voxel of another "
            "changed object's: one connected change, whose cluster centre can lie in one box "
            "only): " + "; ".join(parts) + ". Groups / objects is about the best one-to-one TPR "
            "a detector of connected change reaches; not a strict bound, since the octree may "
            "split a group where the camera never saw the shared surfaces.")


def summary_entry(by_rule, margin, profile="", touching=None):
    """summary.json entry of one data set: default parameters per class under the one-to-one
    rule (top level, as before) and under each rule (``rules``), the prototype, the grid."""
    scores = by_rule["one-to-one"]
    out = {"margin_m": margin, "profile": profile or "robot",
           "rules": {rule: {k: s[grid.DEFAULT][k].as_dict() for k in CLASSES}
                     for rule, s in by_rule.items()}}
    for kind in CLASSES:
        s = scores.get(grid.DEFAULT, {}).get(kind)
        if s is not None:
            d = s.as_dict()
            d["volume_error_median"], d["volume_ratio_median"] = volume_errors(s)
            out[kind] = d
    if touching:
        out["touching_changes"] = {k: {"objects": n, "groups": g, "groups_per_object": g / n if n else None}
                                   for k, (n, g) in touching.items()}
    if "prototype" in scores:
        out["prototype_exceeding"] = scores["prototype"]["exceeding"].as_dict()
    points = grid.table9() + grid.real_grid()
    out["grid"] = {label: {k: scores[label][k].as_dict() for k in CLASSES}
                   for label, _ in points if label in scores}
    if any(label in scores for label, _ in grid.real_grid()):
        cov = by_rule["coverage"]
        out["grid_coverage"] = {label: {k: cov[label][k].as_dict() for k in CLASSES}
                                for label, _ in grid.real_grid() if label in cov}
    return out


def real_grid_table(by_rule, kind):
    """One class over the real-data grid, both rules side by side."""
    rows = []
    for label, params in grid.real_grid():
        row = [f"{params['tolerance_m']:g}", params["min_cells"]]
        for rule in by_rule:
            s = by_rule[rule].get(label, {}).get(kind)
            row += ["-", "-"] if s is None else [pct(s.tpr), pct(s.fpr)]
        rows.append(row)
    header = ["tolerance [m]", "min cells"]
    for rule in by_rule:
        header += [f"TPR ({rule})", f"FPR ({rule})"]
    return _table(header, rows)


# Issue 14: per class, on every set, with the default parameters.
TARGETS = {"coverage": (0.98, 0.02), "one-to-one": (0.95, 0.05)}


def targets_table(sets):
    """Markdown table: per set, rule and class, TPR/FPR against the targets, and met or not."""
    rows = []
    for name, by_rule in sets:
        for rule, (tpr_min, fpr_max) in TARGETS.items():
            for kind in CLASSES:
                s = by_rule.get(rule, {}).get(grid.DEFAULT, {}).get(kind)
                if s is None or s.tpr is None:
                    continue
                ok = s.tpr >= tpr_min and (s.fpr or 0.0) <= fpr_max
                rows.append([name, rule, kind, pct(s.tpr), pct(s.fpr),
                             f">= {100 * tpr_min:g} % / <= {100 * fpr_max:g} %",
                             "met" if ok else "**not met**"])
    return _table(["set", "rule", "class", "TPR", "FPR", "target", ""], rows)
