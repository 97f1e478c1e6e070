"""The real-data set: mOSD captures -> one-frame bags -> build_octree -> detect, scored against
the per-pixel ground truth of mosd.py. The prototype runs on the raw PCD pairs."""
import os

from . import grid, mosd
from .bench import DataSet, PairResult, Recording
from .reports_in import load_detections, load_prototype, octree_resolution

# Where the captures are read from (never copied into the repo); MOSD_DIR overrides.
# The project's shared/ folder sits beside the repository (as on CI); /work/shared is this
# workplace's copy of it.
_BESIDE_REPO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "data", "mosd")
MOSD_DIR = os.environ.get("MOSD_DIR") or next(
    (d for d in (os.path.normpath(_BESIDE_REPO), "/work/shared/data/mosd") if os.path.isdir(d)),
    os.path.normpath(_BESIDE_REPO))
NAMES = tuple(str(n) for n in range(33, 43))


def dataset(data_dir=MOSD_DIR):
    """DataSet of the ten captures learn33..learn42; pairs: consecutive + 9 random.

    Octrees at 2 cm (the builder's documented setting for small objects): the objects are cups,
    bowls and tins of 5-15 cm, two or three cells wide at the 5 cm default."""
    scenes = {n: os.path.join(data_dir, f"learn{n}.pcd") for n in NAMES}
    return DataSet("real/mOSD", scenes, mosd.pairs(list(NAMES)), frames=1, resolution="vga",
                   trajectory="static camera", with_prototype=True, octree_resolution_m=0.02)


def record(pipe, ds, tick):
    """{name: Recording} with the capture loaded (rec.boxes holds the Capture)."""
    recs = {}
    for name, pcd in sorted(ds.scenes.items()):
        if not os.path.exists(pcd):
            raise FileNotFoundError(f"mOSD capture {pcd} not found (see the data README)")
        rec = Recording(name, pcd, 0, cloud=pcd)
        rec.boxes = mosd.load_capture(pcd, name)
        rec.bag = pipe.capture_bag(pcd, rec.boxes)
        tick(f"{ds.name}: bag {name}")
        rec.octree = pipe.build_octree(rec.bag, ds.octree_resolution_m or None)
        tick(f"{ds.name}: octree {name}")
        tick(f"{ds.name}: capture {name}")   # keeps the step count of DataSet.steps()
        recs[name] = rec
    return recs


def detect_pairs(pipe, ds, recs, tick):
    """[PairResult]; detections inside ambiguous objects are dropped (neither right nor wrong)."""
    margin = octree_resolution(next(iter(recs.values())).octree)
    results = []
    for m, t in ds.pairs:
        truth = mosd.pair_truth(recs[m].boxes, recs[t].boxes)
        pr = PairResult(m, t, truth)
        for label, params in grid.parameter_sets(ds.with_grid):
            dets = load_detections(pipe.detect(recs[m].octree, recs[t].octree, params))
            pr.detections[label] = mosd.without_ambiguous(dets, truth, margin)
            tick(f"{ds.name}: detect {m}->{t} {label}")
        if ds.with_prototype:
            proto = load_prototype(pipe.prototype(recs[m].cloud, recs[t].cloud))
            pr.prototype = mosd.without_ambiguous(proto, truth, margin)
            tick(f"{ds.name}: prototype {m}->{t}")
        results.append(pr)
    return results
