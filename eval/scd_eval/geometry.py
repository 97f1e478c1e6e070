"""Axis-aligned boxes and detections, the two things the scoring compares. Lengths in [m]."""
from dataclasses import dataclass

import numpy as np
from scd_common import boxes

EXCEEDING = "exceeding"
MISSING = "missing"
KINDS = (EXCEEDING, MISSING)


@dataclass(frozen=True, init=False)
class Box(boxes.Box):
    """A ground-truth object: its world axis-aligned box (scd_common.boxes.Box, lengths [m]) with
    the id and type from the truth YAML. Raises ValueError naming the id for a box without volume."""

    id: str = ""
    type: str = "small_box"

    def __init__(self, id, min, max, type="small_box"):
        object.__setattr__(self, "id", id)
        object.__setattr__(self, "type", type)
        try:
            boxes.Box.__init__(self, min, max)
        except boxes.BoxError as err:
            raise ValueError(f"box {id}: {err}") from None


@dataclass(frozen=True)
class Detection:
    """One reported inconsistency cluster: kind, centre, bounds [m], volume [m^3], cells."""

    kind: str
    center: tuple
    min: tuple
    max: tuple
    volume_m3: float = 0.0
    cell_count: int = 0

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"detection kind must be one of {KINDS}, got {self.kind!r}")

    @property
    def bounds_center(self):
        """Centre of the cluster's bounds [m] (less biased than the cell mean for a box seen
        from one side)."""
        return (np.asarray(self.min, float) + np.asarray(self.max, float)) / 2.0
