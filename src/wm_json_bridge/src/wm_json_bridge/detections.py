"""ROS-free copies of spatial_change_detection/Inconsistency(Array) (the node converts)."""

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
