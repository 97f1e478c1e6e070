"""Ground truth of the real mOSD captures (see /work/shared/data/mosd/README.md).

All captures share one static camera pose, so pixel (u, v) looks along the same ray in every
capture. For an ordered pair (model A, target B), with objects = pixels grouped by label // 10
(label >= 20):
- an object of B is *exceeding* if most of its pixels (>= CHANGED_FRACTION) are closer to the
  camera in B than in A by more than DEPTH_CHANGE_M (or had no reading in A);
- an object of A is *missing* if most of its pixels are farther in B by more than DEPTH_CHANGE_M:
  the ray now passes where its surface was (an object merely hidden behind a new one is not
  missing: the octree sees unknown there, not free);
- an object of B is *unmoving* if at most UNCHANGED_FRACTION of its pixels changed;
- objects of either capture in between (partly moved, partly hidden) are *ambiguous*: not a
  change, not a TN.
Each object's box is the 1st..99th percentile bounds of its points, in the camera optical frame.
"""
from dataclasses import dataclass, field

import numpy as np
from scd_common.pcd import read_pcd_fields

from .geometry import Box
from .touching import connected_groups
from .truth import PairTruth

DEPTH_CHANGE_M = 0.02
CHANGED_FRACTION = 0.5
UNCHANGED_FRACTION = 0.2
MIN_OBJECT_PIXELS = 200   # label fragments smaller than this are segmentation crumbs
TOUCH_VOXEL_M = 0.02      # the octree resolution of the real bench: what "touching" means to it


@dataclass
class Capture:
    """One organised capture: xyz (H*W, 3) with NaN for no reading, object group per pixel."""

    name: str
    xyz: np.ndarray
    group: np.ndarray   # label // 10; 0 invalid, 0 table (labels 1..9), >= 2 objects

    @property
    def z(self):
        return self.xyz[:, 2]


def load_capture(path, name=None):
    """Capture from an mOSD PCD (fields label x y z rgba)."""
    fields, _, _ = read_pcd_fields(path)
    xyz = np.column_stack([fields["x"], fields["y"], fields["z"]]).astype(np.float64)
    return Capture(name or path, xyz, (fields["label"] // 10).astype(np.int64))


def _box(capture, mask, oid):
    pts = capture.xyz[mask]
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    lo, hi = np.percentile(pts, 1, axis=0), np.percentile(pts, 99, axis=0)
    hi = np.maximum(hi, lo + 1e-3)   # a flat object still needs a box with volume
    return Box(oid, tuple(lo), tuple(hi), "object")


def _objects(capture):
    """[(group id, pixel mask)] of the capture's objects big enough to count."""
    out = []
    for g in np.unique(capture.group):
        mask = (capture.group == g) & np.isfinite(capture.z)
        if g >= 2 and mask.sum() >= MIN_OBJECT_PIXELS:
            out.append((int(g), mask))
    return out


@dataclass
class MosdPairTruth(PairTruth):
    """PairTruth plus the ambiguous objects (neither changes nor negatives) and, per kind, how
    many groups of touching changes there are (touching.py: the one-to-one reference)."""

    ambiguous: list = field(default_factory=list)
    change_groups: dict = field(default_factory=dict)


def pair_truth(model, target):
    """MosdPairTruth of capture model -> capture target."""
    truth = MosdPairTruth()
    za, zb = model.z, target.z
    closer = np.isnan(za) | (za - zb > DEPTH_CHANGE_M)      # NaN in zb compares False
    surfaces = {"exceeding": [], "missing": []}
    for g, mask in _objects(target):
        frac = float(np.mean(closer[mask]))
        box = _box(target, mask, f"{target.name}:obj{g}")
        if frac >= CHANGED_FRACTION:
            truth.exceeding.append(box)
            surfaces["exceeding"].append(target.xyz[mask & closer])
        elif frac <= UNCHANGED_FRACTION:
            truth.unmoving.append(box)
        else:
            truth.ambiguous.append(box)
    farther = zb - za > DEPTH_CHANGE_M
    for g, mask in _objects(model):
        frac = float(np.mean(farther[mask]))
        box = _box(model, mask, f"{model.name}:obj{g}")
        if frac >= CHANGED_FRACTION:
            truth.missing.append(box)
            surfaces["missing"].append(model.xyz[mask & farther])
        elif frac > UNCHANGED_FRACTION:
            # Partly gone (moved by less than its size, or partly hidden by what came in front):
            # a missing cluster over its vacated part is neither right nor wrong.
            truth.ambiguous.append(box)
    truth.change_groups = {kind: connected_groups(pts, TOUCH_VOXEL_M) for kind, pts in surfaces.items()}
    return truth


def capture_points(capture):
    """(N, 3) finite points of a capture [m], camera optical frame, for the octree builder."""
    pts = capture.xyz
    return pts[np.all(np.isfinite(pts), axis=1)]
