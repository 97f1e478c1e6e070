"""Axis-aligned boxes: corners <-> centre/size, and scaling by one corner (ROS-free).

All lengths are in metres, in the frame the caller works in (the tools use ``world``).
"""
from dataclasses import dataclass
import math
from typing import Sequence, Tuple

Vec3 = Tuple[float, float, float]

#: Smallest edge a box may have [m]; the corner handle cannot shrink a box below this.
DEFAULT_MIN_SIZE_M = 0.01


class GeometryError(ValueError):
    """A box or vector is malformed (wrong length, NaN, non-positive size)."""


def as_vec3(value: Sequence[float], what: str) -> Vec3:
    """Return ``value`` as a tuple of three finite floats.

    Raises:
        GeometryError: ``value`` is not a sequence of three finite numbers.
    """
    try:
        items = [float(v) for v in value]
    except (TypeError, ValueError):
        raise GeometryError(f"{what} must be a list of 3 numbers, got {value!r}") from None
    if len(items) != 3:
        raise GeometryError(f"{what} must have 3 elements, got {len(items)}: {value!r}")
    if not all(math.isfinite(v) for v in items):
        raise GeometryError(f"{what} must be finite, got {value!r}")
    return (items[0], items[1], items[2])


@dataclass(frozen=True)
class Box:
    """An axis-aligned box given by its centre [m] and edge lengths [m]."""

    center: Vec3
    size: Vec3

    def __post_init__(self):
        object.__setattr__(self, "center", as_vec3(self.center, "center"))
        object.__setattr__(self, "size", as_vec3(self.size, "size"))
        if any(s <= 0.0 for s in self.size):
            raise GeometryError(f"size must be > 0 on every axis, got {list(self.size)}")

    @classmethod
    def from_corners(cls, a: Sequence[float], b: Sequence[float]) -> "Box":
        """Box spanned by two opposite corners given in any order.

        Raises:
            GeometryError: the corners coincide on some axis (the box would be flat).
        """
        a = as_vec3(a, "corner")
        b = as_vec3(b, "corner")
        lo = tuple(min(p, q) for p, q in zip(a, b))
        hi = tuple(max(p, q) for p, q in zip(a, b))
        return cls.from_min_max(lo, hi)

    @classmethod
    def from_min_max(cls, lo: Sequence[float], hi: Sequence[float]) -> "Box":
        """Box from its min and max corners.

        Raises:
            GeometryError: ``hi`` is not strictly greater than ``lo`` on every axis.
        """
        lo = as_vec3(lo, "min")
        hi = as_vec3(hi, "max")
        if any(h <= low for low, h in zip(lo, hi)):
            raise GeometryError(f"max must be > min on every axis, got min {list(lo)} max {list(hi)}")
        center = tuple((low + h) / 2.0 for low, h in zip(lo, hi))
        size = tuple(h - low for low, h in zip(lo, hi))
        return cls(center, size)

    @property
    def min(self) -> Vec3:
        """The corner with the smallest coordinates [m]."""
        return tuple(c - s / 2.0 for c, s in zip(self.center, self.size))

    @property
    def max(self) -> Vec3:
        """The corner with the largest coordinates [m]."""
        return tuple(c + s / 2.0 for c, s in zip(self.center, self.size))

    @property
    def volume_m3(self) -> float:
        return self.size[0] * self.size[1] * self.size[2]

    def moved_to(self, center: Sequence[float]) -> "Box":
        """The same box with a new centre [m]."""
        return Box(center, self.size)

    def translated(self, offset: Sequence[float]) -> "Box":
        """The same box shifted by ``offset`` [m]."""
        off = as_vec3(offset, "offset")
        return Box(tuple(c + o for c, o in zip(self.center, off)), self.size)

    def scaled_to_corner(self, corner: Sequence[float], min_size_m: float = DEFAULT_MIN_SIZE_M) -> "Box":
        """Move the max corner to ``corner`` while the min corner stays where it is.

        This is what the region tool's corner handle does. A corner dragged past (or too close to)
        the fixed corner is clamped so every edge stays at least ``min_size_m`` long.

        Raises:
            GeometryError: ``corner`` is malformed or ``min_size_m`` is not positive.
        """
        if not min_size_m > 0.0:
            raise GeometryError(f"min_size_m must be > 0, got {min_size_m}")
        fixed = self.min
        corner = as_vec3(corner, "corner")
        hi = tuple(max(c, f + min_size_m) for c, f in zip(corner, fixed))
        return Box.from_min_max(fixed, hi)
