"""The dissertation's parameter grid (Table 9) and the default parameter set."""

RATIOS = (0.0, 0.1, 0.2)                              # exceeding_ratio = missing_ratio, 0..1
VOLUMES_M3 = (0.0001, 0.0005, 0.001, 0.002, 0.004)    # volume_threshold [m^3]
DEFAULT = "default"
# The dissertation's best point (ratio 0 %, volume 0.001 m^3), SPEC section 7.
DISSERTATION_BEST = {"exceeding": {"tpr": 0.881, "fpr": 0.333},
                     "missing": {"tpr": 0.878, "fpr": 0.333}}


def label(ratio, volume_m3):
    """Stable name of a grid point, e.g. 'r0.1_v0.0005'."""
    return f"r{ratio:g}_v{volume_m3:g}"


def table9():
    """[(label, {DetectorConfig field: value})] of the 15 grid points, ratio-major."""
    return [(label(r, v), {"exceeding_ratio": r, "missing_ratio": r, "volume_threshold_m3": v})
            for r in RATIOS for v in VOLUMES_M3]


# Real captures: the object-sized filter's evidence threshold through each tolerance, a ROC
# line per tolerance (0 = the fixed-camera profile, 0.04 m = the robot default).
MIN_CELLS = (0, 3, 5, 10, 15, 20, 40)
TOLERANCES_M = (0.0, 0.02, 0.04)


def real_label(tolerance_m, min_cells):
    """Stable name of a real-data grid point, e.g. 't0.02_c10'."""
    return f"t{tolerance_m:g}_c{min_cells}"


def real_grid():
    """[(label, params)] of the real-data grid, tolerance-major."""
    return [(real_label(t, c), {"tolerance_m": t, "min_cells": c})
            for t in TOLERANCES_M for c in MIN_CELLS]


def parameter_sets(with_grid=True, profile="", kind="table9", viewpoints=()):
    """The detector's defaults (no overrides, or the named profile; the sensor positions if
    known) first, then the grid (Table 9's, or the real-data one) if asked."""
    base = {"profile": profile} if profile else {}
    if viewpoints:
        base["viewpoints_m"] = [tuple(p) for p in viewpoints]
    points = (table9() if kind == "table9" else real_grid()) if with_grid else []
    return [(DEFAULT, base)] + [(label, dict(base, **params)) for label, params in points]
