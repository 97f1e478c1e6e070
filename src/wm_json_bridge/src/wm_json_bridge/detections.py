"""ROS-free copies of scd_msgs/Inconsistency(Array) (the node converts)."""

import math
from dataclasses import dataclass, field

EXCEEDING = "exceeding"
MISSING = "missing"


@dataclass
class Detection:
    """One inconsistency cluster. Lengths [m], volume [m^3], in the cycle's frame."""

    kind: str  # EXCEEDING or MISSING
    center: tuple
    volume_m3: float
    min: tuple
    max: tuple
    cell_count: int = 0
    region_id: str = ""
    region_name: str = ""

    def problems(self):
        """Why this detection cannot be used (empty when it is fine)."""
        out = []
        if self.kind not in (EXCEEDING, MISSING):
            out.append("unknown kind %r" % self.kind)
        values = list(self.center) + list(self.min) + list(self.max) + [self.volume_m3]
        if not all(math.isfinite(v) for v in values):
            out.append("non-finite centre, bounds or volume")
        elif any(a > b for a, b in zip(self.min, self.max)):
            out.append("bounds min > max")
        elif self.volume_m3 < 0:
            out.append("negative volume")
        return out

    @property
    def extent_volume_m3(self):
        """Volume of the axis-aligned bounds [m^3]."""
        v = 1.0
        for a, b in zip(self.min, self.max):
            v *= max(b - a, 0.0)
        return v


@dataclass
class Cycle:
    """All inconsistencies of one detection cycle plus where they came from."""

    stamp_s: float
    frame_id: str
    detections: list = field(default_factory=list)
    mode: str = "octree"  # "octree" or "regions"
    model_id: str = ""
    target_id: str = ""
    algorithm: str = ""
    exceeding_ratio: float = 0.0
    missing_ratio: float = 0.0
    volume_threshold_m3: float = 0.0
    source_node: str = ""
    #: Robot whose detector sent the cycle; "" = the bridge's robot_id (one robot).
    robot_id: str = ""


def merge_touching(dets, gap_m):
    """Merges exceeding detections whose bounds are within ``gap_m`` [m] of each other on every
    axis (transitively) into one detection each; other detections pass unchanged.

    Why: in regions mode the detector clusters the occupied cells of each free region separately,
    so one new box standing across two free regions arrives as two exceedings. The merged
    detection has the summed volume and cell count, the union of the bounds, the volume-weighted
    centre, no region id and the merged region ids as its region name.
    """
    exc = [d for d in dets if d.kind == EXCEEDING]
    first_of = {id(g[0]): g for g in _touching_groups(exc, gap_m)}
    merged_away = {id(d) for g in first_of.values() for d in g[1:]}
    out = []  # input order kept: a merged group sits where its first member was
    for d in dets:
        if id(d) in first_of:
            g = first_of[id(d)]
            out.append(g[0] if len(g) == 1 else _merged(g))
        elif id(d) not in merged_away:
            out.append(d)
    return out


def _touching_groups(dets, gap_m):
    parent = list(range(len(dets)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i in range(len(dets)):
        for j in range(i + 1, len(dets)):
            if all(
                dets[i].min[a] - gap_m <= dets[j].max[a]
                and dets[j].min[a] - gap_m <= dets[i].max[a]
                for a in range(3)
            ):
                parent[find(i)] = find(j)
    groups = {}
    for i in range(len(dets)):
        groups.setdefault(find(i), []).append(dets[i])
    return list(groups.values())


def merge_groups(dets, group_key):
    """Merges the detections for which ``group_key(d)`` gives the same non-None key into one
    each (see _merged); the others pass unchanged. Input order is kept."""
    groups = {}
    for d in dets:
        key = group_key(d)
        if key is not None:
            groups.setdefault(key, []).append(d)
    first = {id(g[0]): g for g in groups.values() if len(g) > 1}
    merged_away = {id(d) for g in first.values() for d in g[1:]}
    return [_merged(first[id(d)]) if id(d) in first else d for d in dets if id(d) not in merged_away]


def _merged(group):
    vol = sum(d.volume_m3 for d in group)
    if vol > 0:
        center = tuple(sum(d.center[a] * d.volume_m3 for d in group) / vol for a in range(3))
    else:
        center = tuple(sum(d.center[a] for d in group) / len(group) for a in range(3))
    return Detection(
        kind=group[0].kind,
        center=center,
        volume_m3=vol,
        min=tuple(min(d.min[a] for d in group) for a in range(3)),
        max=tuple(max(d.max[a] for d in group) for a in range(3)),
        cell_count=sum(d.cell_count for d in group),
        region_id="",
        region_name="+".join(d.region_id or d.region_name for d in group),
    )
