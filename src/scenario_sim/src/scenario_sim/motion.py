"""Moving scene objects: a piecewise-linear path walked at constant speed (a person crossing the
aisle while the robot drives). ROS-free.

Scene YAML key `trajectory` of an object (instead of `pose` / `on_rack`):
    trajectory: {waypoints: [[x, y, z], ...], speed_mps: 1.2, start_s: 0.0, rpy_deg: [0, 0, 0]}
Waypoints are positions of the bottom-face centre in `world` [m]; the object stands at the first
one until start_s [s, recording time], walks the polyline at speed_mps [m/s], then stays at the
last one. rpy_deg [deg] is its constant orientation.
"""
from dataclasses import dataclass

import numpy as np

_KEYS = {"waypoints", "speed_mps", "start_s", "rpy_deg"}


class MotionError(ValueError):
    """A trajectory that cannot be walked; the message names the key."""


@dataclass
class MotionPath:
    """Waypoints (N, 3) [m] walked at speed_mps [m/s] from start_s [s]."""

    waypoints_m: np.ndarray
    speed_mps: float
    start_s: float = 0.0

    def __post_init__(self):
        self.waypoints_m = np.asarray(self.waypoints_m, dtype=float)
        w = self.waypoints_m
        if w.ndim != 2 or w.shape[0] < 2 or w.shape[1] != 3 or not np.all(np.isfinite(w)):
            raise MotionError("trajectory waypoints must be >= 2 points [x, y, z] of finite numbers [m]")
        if not (np.isfinite(self.speed_mps) and self.speed_mps > 0):
            raise MotionError(f"trajectory speed_mps must be > 0, got {self.speed_mps}")
        if not (np.isfinite(self.start_s) and self.start_s >= 0):
            raise MotionError(f"trajectory start_s must be >= 0, got {self.start_s}")
        self._arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(w, axis=0), axis=1))])
        if self._arc[-1] <= 0:
            raise MotionError("trajectory waypoints must not all be the same point")

    @property
    def end_s(self):
        """Recording time [s] at which the last waypoint is reached."""
        return self.start_s + self._arc[-1] / self.speed_mps

    def position_at(self, t_s):
        """Bottom-face centre [m] at recording time t_s [s]."""
        s = np.clip((t_s - self.start_s) * self.speed_mps, 0.0, self._arc[-1])
        return np.array([np.interp(s, self._arc, self.waypoints_m[:, i]) for i in range(3)])

    def offset_at(self, t_s):
        """4x4 world translation from the object's pose at the first waypoint to its pose at t_s."""
        out = np.eye(4)
        out[:3, 3] = self.position_at(t_s) - self.waypoints_m[0]
        return out

    def swept_bounds(self, half_extent_m):
        """(min, max) [m] of the space the object passes: the waypoints' bounds grown by
        half_extent_m (3,) on each side (z from the bottom face)."""
        h = np.asarray(half_extent_m, dtype=float)
        lo = self.waypoints_m.min(axis=0) - [h[0], h[1], 0.0]
        hi = self.waypoints_m.max(axis=0) + [h[0], h[1], 2 * h[2]]
        return lo, hi

    def ground_truth(self):
        """Dict for the ground-truth YAML."""
        return {"waypoints": [[round(float(v), 6) for v in p] for p in self.waypoints_m],
                "speed_mps": float(self.speed_mps), "start_s": float(self.start_s),
                "end_s": round(float(self.end_s), 6)}


def parse_motion(entry):
    """(MotionPath, rpy_deg) from a scene object's `trajectory` mapping; raises MotionError."""
    if not isinstance(entry, dict):
        raise MotionError("trajectory must be a mapping {waypoints, speed_mps, start_s, rpy_deg}")
    unknown = set(entry) - _KEYS
    if unknown:
        raise MotionError(f"trajectory: unknown keys {sorted(map(str, unknown))}")
    if "waypoints" not in entry or "speed_mps" not in entry:
        raise MotionError("trajectory needs waypoints and speed_mps")
    try:
        waypoints = np.asarray(entry["waypoints"], dtype=float)
        speed = float(entry["speed_mps"])
        start = float(entry.get("start_s", 0.0))
        rpy = np.asarray(entry.get("rpy_deg", [0, 0, 0]), dtype=float)
    except (TypeError, ValueError) as e:
        raise MotionError(f"trajectory: not numbers: {e}") from e
    if rpy.shape != (3,):
        raise MotionError("trajectory rpy_deg needs 3 numbers [deg]")
    return MotionPath(waypoints, speed, start), rpy
