"""The data sets the bench runs: the reproduction (Table 7), its CI miniature, the second set."""
import os

from . import table7
from .bench import DataSet

EVAL_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPRO_DIR = os.path.join(EVAL_DIR, "scenarios", "repro")
SECOND_DIR = os.path.join(EVAL_DIR, "scenarios", "second")
# World box the prototype's merged clouds are cut to: the reproduction's searchable space.
REPRO_CROP = ((-1.25, -0.65, 0.37), (1.28, 0.68, 1.40))


def repro(frames=60, resolution="vga"):
    """Five scenarios, all 20 ordered pairs, the Table 9 grid and the prototype."""
    scenes = {n: os.path.join(REPRO_DIR, f"scenario_{n}.yaml") for n in table7.SCENARIOS}
    return DataSet("reproduction", scenes, table7.ordered_pairs(),
                   searchable=os.path.join(REPRO_DIR, "searchable.yaml"), frames=frames,
                   resolution=resolution, seed_base=100, crop=REPRO_CROP)


def ci(frames=12):
    """The CI miniature: scenarios 1 and 2 (a box added, one removed, two unmoving), both
    orders, QVGA, few frames, default parameters only, no prototype."""
    scenes = {n: os.path.join(REPRO_DIR, f"scenario_{n}.yaml") for n in (1, 2)}
    return DataSet("ci", scenes, [(1, 2), (2, 1)],
                   searchable=os.path.join(REPRO_DIR, "searchable.yaml"), frames=frames,
                   resolution="qvga", seed_base=100, with_grid=False, with_prototype=False)


def _second(name, a, b, searchable, **kw):
    scenes = {"a": os.path.join(SECOND_DIR, f"{a}.yaml"),
              "b": os.path.join(SECOND_DIR, f"{b}.yaml")}
    return DataSet(name, scenes, [("a", "b"), ("b", "a")],
                   searchable=os.path.join(SECOND_DIR, searchable), with_prototype=False, **kw)


AISLE_FREE = ((-2.0, -1.45, 0.1), (2.0, -0.7, 1.8))
# The floor beyond each end of the aisle's racks, where the pallets stand (racks end at |x| 2.05).
FLOOR_AREAS = (((-3.5, -0.65, 0.06), (-2.1, 0.65, 1.9)), ((2.1, -0.65, 0.06), (3.5, 0.65, 1.9)))


def second(frames=60, resolution="vga"):
    """The set nobody tunes on: other layouts and sizes, pallets, a person, the aisle pass
    (octree and regions mode), stronger noise. Default parameters and the grid, no prototype."""
    common = dict(frames=frames, resolution=resolution)
    return [
        _second("second/layout3", "layout3_a", "layout3_b", "searchable_layout3.yaml",
                seed_base=200, **common),
        _second("second/aisle", "aisle_a", "aisle_b", "searchable_aisle.yaml",
                trajectory="aisle", seed_base=210, **common),
        _second("second/aisle-regions", "aisle_a", "aisle_b", "searchable_aisle.yaml",
                trajectory="aisle", seed_base=210, mode="regions", aisle=AISLE_FREE,
                floor_areas=FLOOR_AREAS, **common),
        DataSet("second/noise-x2", {n: os.path.join(REPRO_DIR, f"scenario_{n}.yaml")
                                    for n in (1, 2, 3)},
                table7.ordered_pairs((1, 2, 3)),
                searchable=os.path.join(REPRO_DIR, "searchable.yaml"), seed_base=220,
                noise_scale=2.0, with_prototype=False, **common),
    ]


def real_sets():
    """Every real set found under the shared data root (real_bench.discover)."""
    from . import real_bench
    return real_bench.discover()


def real(folder):
    """One real set by folder name under the shared data root."""
    from . import real_bench
    return real_bench.dataset(os.path.join(real_bench.REAL_DATA_DIR, folder))


def repro_ideal(frames=60, resolution="vga"):
    """The reproduction recorded without sensor noise and without calibration error: the
    prototype's own assumption ("exactly the same if there were no changes"), and an upper
    bound for the detector. Default parameters only."""
    ds = repro(frames, resolution)
    ds.name, ds.sim_args, ds.with_grid = "reproduction/ideal", ("--ideal",
                                                                "--no-calibration-error"), False
    return ds
