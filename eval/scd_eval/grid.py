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


def parameter_sets(with_grid=True):
    """The detector's defaults (no overrides) first, then the grid if asked."""
    return [(DEFAULT, {})] + (table9() if with_grid else [])
