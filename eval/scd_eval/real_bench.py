"""The real-data sets: every folder under the shared data root that holds a README (or
MANIFEST) and organised Kinect captures as PCD files (mOSD layout: fields label x y z rgba,
camera optical frame, one static camera pose per folder). Each capture -> a one-frame bag ->
build_octree -> detect, scored against the per-pixel ground truth of mosd.py. The prototype runs
on the raw PCD pairs.

A set added later is found the same way: nothing here names the folders.
"""
import glob
import itertools
import os
import re

from . import mosd
from .bench import DataSet, PairResult, Recording, add_prototype
from .reports_in import load_detections

# Where the sets are read from (never copied into the repo); REAL_DATA_DIR overrides. The
# project's shared/ folder sits beside the repository (as on CI); /work/shared is this
# workplace's copy of it.
_BESIDE_REPO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "data")
REAL_DATA_DIR = os.environ.get("REAL_DATA_DIR") or next(
    (d for d in (os.path.normpath(_BESIDE_REPO), "/work/shared/data") if os.path.isdir(d)),
    os.path.normpath(_BESIDE_REPO))
# All captures of a set share one static camera pose (their READMEs say so): nothing moved
# between two recordings but the objects, which is the detector's fixed-camera profile.
PROFILE = "fixed-camera"
#: the captures' world is the camera's optical frame, sensor at its origin (the data READMEs)
SENSOR_ORIGIN_M = (0.0, 0.0, 0.0)
OCTREE_RESOLUTION_M = 0.02   # the builder's setting for table-top objects of 5-30 cm


def capture_key(path):
    """Sort key of a capture file: (prefix, number), e.g. learn17.pcd -> ("learn", 17)."""
    m = re.match(r"(.*?)(\d+)$", os.path.splitext(os.path.basename(path))[0])
    return (m.group(1), int(m.group(2))) if m else (os.path.basename(path), -1)


def consecutive_pairs(names):
    """Every consecutive ordered pair, in both directions: a -> b and b -> a."""
    forward = list(zip(names, names[1:]))
    return forward + [(b, a) for a, b in forward]


def all_ordered_pairs(names):
    """Every ordered pair of distinct captures: a stand-in for unseen pairs of the same rig."""
    return list(itertools.permutations(names, 2))


def is_real_set(folder):
    """A folder with a README or MANIFEST and PCD captures."""
    described = any(glob.glob(os.path.join(folder, pat)) for pat in ("README*", "MANIFEST*", "manifest*"))
    return described and bool(glob.glob(os.path.join(folder, "*.pcd")))


def discover(root=REAL_DATA_DIR):
    """[DataSet] of every real set under root, by folder name: its consecutive pairs (with the
    grid and the prototype), then all its ordered pairs (defaults only)."""
    if not os.path.isdir(root):
        return []
    folders = [os.path.join(root, d) for d in sorted(os.listdir(root))
               if is_real_set(os.path.join(root, d))]
    return [ds for f in folders for ds in (dataset(f), all_pairs_dataset(f))]


def dataset(folder):
    """DataSet of one folder of captures: consecutive pairs both ways, real-data grid."""
    files = sorted(glob.glob(os.path.join(folder, "*.pcd")), key=capture_key)
    scenes = {os.path.splitext(os.path.basename(f))[0]: f for f in files}
    return DataSet(f"real/{os.path.basename(os.path.normpath(folder))}", scenes,
                   consecutive_pairs(list(scenes)), frames=1, resolution="vga",
                   trajectory="static camera", with_prototype=True,
                   octree_resolution_m=OCTREE_RESOLUTION_M, profile=PROFILE, grid_kind="real",
                   viewpoints=(SENSOR_ORIGIN_M,))


def all_pairs_dataset(folder):
    """DataSet of every ordered pair of a folder's captures, default parameters only: the
    defaults were chosen on the consecutive pairs, so the other pairs test whether they hold on
    pairs nobody looked at (the held-out set is captures of the same kind)."""
    ds = dataset(folder)
    ds.name += "/all-pairs"
    ds.pairs = all_ordered_pairs(list(ds.scenes))
    ds.with_grid = ds.with_prototype = ds.per_pair_table = False
    return ds


def record(pipe, ds, tick):
    """{name: Recording} with the capture loaded (rec.boxes holds the Capture)."""
    recs = {}
    for name, pcd in ds.scenes.items():
        if not os.path.exists(pcd):
            raise FileNotFoundError(f"capture {pcd} not found (see the data README)")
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
    """[PairResult]; the truth carries the ambiguous objects, which the scoring rules handle."""
    results = []
    for m, t in ds.pairs:
        truth = mosd.pair_truth(recs[m].boxes, recs[t].boxes)
        pr = PairResult(m, t, truth)
        for label, params in ds.parameter_sets():
            pr.detections[label] = load_detections(pipe.detect(recs[m].octree, recs[t].octree, params))
            tick(f"{ds.name}: detect {m}->{t} {label}")
        add_prototype(pipe, ds, recs, pr, tick)
        results.append(pr)
    return results
