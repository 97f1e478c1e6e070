"""Axis-aligned boxes [m]: one type for regions, searchable spaces, truth objects and bounds.

A ``Box`` always has volume (max > min on every axis); operations that could produce an empty or
flat box (``intersection``, ``grown`` with a negative margin) return None instead. Methods that
take ``other`` accept a Box or anything with ``min`` and ``max`` corners (a detection, say).
"""
from dataclasses import dataclass
import math
from typing import Optional, Sequence, Tuple

import numpy as np

Vec3 = Tuple[float, float, float]


class BoxError(ValueError):
    """A box or vector is malformed (wrong length, NaN, non-positive size)."""


def as_vec3(value: Sequence[float], what: str) -> Vec3:
    """Return ``value`` as a tuple of three finite floats.

    Raises:
        BoxError: ``value`` is not a sequence of three finite numbers.
    """
    try:
        items = [float(v) for v in value]
    except (TypeError, ValueError):
        raise BoxError(f"{what} must be a list of 3 numbers, got {value!r}") from None
    if len(items) != 3:
        raise BoxError(f"{what} must have 3 elements, got {len(items)}: {value!r}")
    if not all(math.isfinite(v) for v in items):
        raise BoxError(f"{what} must be finite, got {value!r}")
    return (items[0], items[1], items[2])


@dataclass(frozen=True)
class Box:
    """An axis-aligned box given by its min and max corners [m].

    Raises:
        BoxError: a corner is malformed, or max is not > min on every axis.
    """

    min: Vec3
    max: Vec3

    def __post_init__(self):
        lo = as_vec3(self.min, "min")
        hi = as_vec3(self.max, "max")
        if any(h <= low for low, h in zip(lo, hi)):
            raise BoxError(f"max must be > min on every axis, got min {list(lo)} max {list(hi)}")
        object.__setattr__(self, "min", lo)
        object.__setattr__(self, "max", hi)

    @classmethod
    def from_center_size(cls, center: Sequence[float], size: Sequence[float]) -> "Box":
        """Box from its centre [m] and edge lengths [m].

        Raises:
            BoxError: malformed vectors, or a size that is not > 0 on every axis.
        """
        center = as_vec3(center, "center")
        size = as_vec3(size, "size")
        if any(s <= 0.0 for s in size):
            raise BoxError(f"size must be > 0 on every axis, got {list(size)}")
        return cls(tuple(c - s / 2.0 for c, s in zip(center, size)),
                   tuple(c + s / 2.0 for c, s in zip(center, size)))

    @classmethod
    def from_corners(cls, a: Sequence[float], b: Sequence[float]) -> "Box":
        """Box spanned by two opposite corners given in any order.

        Raises:
            BoxError: the corners coincide on some axis (the box would be flat).
        """
        a = as_vec3(a, "corner")
        b = as_vec3(b, "corner")
        return cls(tuple(min(p, q) for p, q in zip(a, b)), tuple(max(p, q) for p, q in zip(a, b)))

    @classmethod
    def of_points(cls, points) -> "Box":
        """The bounds of (N, 3) points [m].

        Raises:
            BoxError: no points, or the points are flat on some axis.
        """
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        if not len(pts):
            raise BoxError("no points to bound")
        return cls(tuple(pts.min(axis=0).tolist()), tuple(pts.max(axis=0).tolist()))

    @property
    def center(self) -> Vec3:
        """Geometric centre [m]."""
        return tuple((a + b) / 2.0 for a, b in zip(self.min, self.max))

    @property
    def size(self) -> Vec3:
        """Edge lengths [m]."""
        return tuple(b - a for a, b in zip(self.min, self.max))

    @property
    def volume_m3(self) -> float:
        sx, sy, sz = self.size
        return sx * sy * sz

    def contains(self, point: Sequence[float], margin_m: float = 0.0) -> bool:
        """True if ``point`` lies in the box grown by ``margin_m`` on every side (borders count)."""
        return all(a - margin_m <= float(p) <= b + margin_m for p, a, b in zip(point, self.min, self.max))

    def touches(self, other, margin_m: float = 0.0) -> bool:
        """True if ``other`` meets the box grown by ``margin_m`` (sharing a face counts)."""
        return all(float(lo) <= b + margin_m and float(hi) >= a - margin_m
                   for lo, hi, a, b in zip(other.min, other.max, self.min, self.max))

    def overlaps(self, other) -> bool:
        """True if ``other`` shares a volume > 0 with the box (touching is not overlap)."""
        return all(float(lo) < b and float(hi) > a
                   for lo, hi, a, b in zip(other.min, other.max, self.min, self.max))

    def intersection(self, other) -> Optional["Box"]:
        """The overlap box, or None when the boxes share no volume."""
        lo = tuple(max(a, float(b)) for a, b in zip(self.min, other.min))
        hi = tuple(min(a, float(b)) for a, b in zip(self.max, other.max))
        if any(h <= low for low, h in zip(lo, hi)):
            return None
        return Box(lo, hi)

    def overlap_volume_m3(self, other) -> float:
        """Volume [m^3] shared with ``other`` (0 when they do not overlap)."""
        inter = self.intersection(other)
        return 0.0 if inter is None else inter.volume_m3

    def coverage(self, other) -> float:
        """Fraction (0..1) of this box's volume inside ``other``."""
        return self.overlap_volume_m3(other) / self.volume_m3

    def grown(self, margin_m: float) -> Optional["Box"]:
        """The box moved outwards by ``margin_m`` on every face (inwards when negative); None
        when a negative margin leaves no volume."""
        lo = tuple(a - margin_m for a in self.min)
        hi = tuple(b + margin_m for b in self.max)
        if any(h <= low for low, h in zip(lo, hi)):
            return None
        return Box(lo, hi)

    def distance_to(self, point: Sequence[float]) -> float:
        """Euclidean distance [m] from ``point`` to the box, 0 inside."""
        d = [max(a - float(p), 0.0, float(p) - b) for p, a, b in zip(point, self.min, self.max)]
        return math.sqrt(sum(v * v for v in d))

    def moved_to(self, center: Sequence[float]) -> "Box":
        """The same box with a new centre [m]."""
        return Box.from_center_size(center, self.size)

    def translated(self, offset: Sequence[float]) -> "Box":
        """The same box shifted by ``offset`` [m]."""
        off = as_vec3(offset, "offset")
        return Box(tuple(a + o for a, o in zip(self.min, off)), tuple(b + o for b, o in zip(self.max, off)))

    def scaled_to_corner(self, corner: Sequence[float], min_size_m: float) -> "Box":
        """Move the max corner to ``corner`` while the min corner stays where it is.

        A corner dragged past (or too close to) the fixed corner is clamped so every edge stays
        at least ``min_size_m`` [m] long (what an interactive corner handle needs).

        Raises:
            BoxError: ``corner`` is malformed or ``min_size_m`` is not positive.
        """
        if not min_size_m > 0.0:
            raise BoxError(f"min_size_m must be > 0, got {min_size_m}")
        corner = as_vec3(corner, "corner")
        return Box(self.min, tuple(max(c, f + min_size_m) for c, f in zip(corner, self.min)))
