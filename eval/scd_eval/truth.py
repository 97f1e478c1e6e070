"""Ground truth of one ordered (model, target) pair, from two scenario_sim truth YAMLs.

An object that is in both recordings with the same id and bounds is *unmoving*; one only in the
model (or moved) is a *missing* change at its model bounds; one only in the target (or moved) is an
*exceeding* change at its target bounds. An object moved along one axis by less than its own size
still fills the overlap of its two places in both recordings, which no comparison can call a
change: its changes are the parts of each place outside the other (as the real sets' per-pixel
truth counts only what moved). Fixtures (racks, the floor) are never changes.
"""
from dataclasses import dataclass, field

import numpy as np
import yaml

from .geometry import Box

FIXTURE_TYPES = frozenset({"rack", "floor"})
SAME_POSE_TOLERANCE_M = 0.01   # bounds closer than this are "the same place"


class TruthError(ValueError):
    """A truth file that cannot be used; the message names the file and the entry."""


@dataclass
class PairTruth:
    """What changed from model to target: exceeding and missing boxes, and unmoving ones."""

    exceeding: list = field(default_factory=list)
    missing: list = field(default_factory=list)
    unmoving: list = field(default_factory=list)

    def counts(self):
        """(exceeding, missing, unmoving), the columns of the dissertation's Table 7."""
        return len(self.exceeding), len(self.missing), len(self.unmoving)

    def changes(self, kind):
        """The changes of one kind ('exceeding' or 'missing')."""
        return {"exceeding": self.exceeding, "missing": self.missing}[kind]


def boxes_from_truth(data, where="truth"):
    """{id: Box} of the non-fixture objects of a parsed truth document. Raises TruthError."""
    if not isinstance(data, dict) or not isinstance(data.get("objects"), list):
        raise TruthError(f"{where}: needs a list under 'objects'")
    boxes = {}
    for i, obj in enumerate(data["objects"]):
        try:
            oid, otype = str(obj["id"]), str(obj.get("type", "box"))
            lo, hi = obj["aabb"]["min"], obj["aabb"]["max"]
            box = Box(oid, tuple(float(v) for v in lo), tuple(float(v) for v in hi), otype)
        except (KeyError, TypeError, ValueError) as e:
            raise TruthError(f"{where}: object #{i}: {e}") from e
        if otype in FIXTURE_TYPES:
            continue
        if oid in boxes:
            raise TruthError(f"{where}: duplicate object id {oid!r}")
        boxes[oid] = box
    return boxes


def load_truth(path):
    """{id: Box} from a truth YAML file. Raises TruthError (or OSError if unreadable)."""
    with open(path) as f:
        return boxes_from_truth(yaml.safe_load(f), str(path))


def same_place(a, b, tol_m=SAME_POSE_TOLERANCE_M):
    """True if two boxes have bounds within tol_m of each other on every face."""
    return bool(np.all(np.abs(np.subtract(a.min, b.min)) <= tol_m)
                and np.all(np.abs(np.subtract(a.max, b.max)) <= tol_m))


def pair_truth(model, target):
    """PairTruth from the {id: Box} of the model and of the target recording."""
    truth = PairTruth()
    for oid in sorted(set(model) | set(target)):
        m, t = model.get(oid), target.get(oid)
        if m is not None and t is not None and same_place(m, t):
            truth.unmoving.append(t)
            continue
        if m is not None and t is not None:
            m, t = outside_part(m, t), outside_part(t, m)
        if m is not None:
            truth.missing.append(m)
        if t is not None:
            truth.exceeding.append(t)
    return truth


def outside_part(box, other):
    """The part of box outside other, when that part is a box (other overlaps it from one side
    along one axis); else box itself."""
    lo, hi = list(box.min), list(box.max)
    cut = None
    for axis in range(3):
        a, b, oa, ob = box.min[axis], box.max[axis], other.min[axis], other.max[axis]
        if ob <= a or oa >= b:
            return box                       # no overlap
        if oa <= a and ob >= b:
            continue                         # other spans box on this axis
        if cut is not None or (oa > a and ob < b):
            return box                       # overlap from more than one side: not a box
        cut = axis
        if oa > a:
            hi[axis] = oa
        else:
            lo[axis] = ob
    if cut is None:
        return box                           # box inside other: leave the whole box
    return Box(box.id, tuple(lo), tuple(hi), box.type)
