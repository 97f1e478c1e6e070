"""Least-squares rigid transform between point sets, and the ee_link -> camera_link solve (ROS-free).

Conventions: lengths in metres, quaternions (x, y, z, w), ``T_a_b`` maps coordinates in frame b
to frame a (``p_a = R p_b + t``), as tf's lookup_transform(a, b) does.
"""
from dataclasses import dataclass
import math
from typing import Sequence, Tuple

import numpy as np
from scd_common.rotations import matrix_from_quaternion, quaternion_from_matrix


class DegenerateError(ValueError):
    """The points cannot define a rigid transform (too few, too close, or collinear)."""


def check_point_spread(points, min_distance_m: float = 0.05, min_line_distance_m: float = 0.02) -> None:
    """Refuse point sets that cannot fix a rotation.

    Every pair must be at least ``min_distance_m`` apart, and (for 3 or more points) some point
    must lie at least ``min_line_distance_m`` off the best-fit line through all of them.

    Raises:
        DegenerateError: fewer than 3 points where needed, points too close, or collinear.
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    for i in range(len(pts)):
        for j in range(i + 1, len(pts)):
            dist = np.linalg.norm(pts[i] - pts[j])
            if dist < min_distance_m:
                raise DegenerateError(f"points {i + 1} and {j + 1} are {dist * 1000:.1f} mm apart "
                                      f"(need >= {min_distance_m * 1000:.0f} mm)")
    if len(pts) >= 3:
        off = line_deviation_m(pts)
        if off < min_line_distance_m:
            raise DegenerateError(f"points are collinear: at most {off * 1000:.1f} mm off a common line "
                                  f"(need >= {min_line_distance_m * 1000:.0f} mm)")


def line_deviation_m(points) -> float:
    """Largest distance [m] of a point from the best-fit line through all points."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    centred = pts - pts.mean(axis=0)
    direction = np.linalg.svd(centred)[2][0]
    off = centred - np.outer(centred @ direction, direction)
    return float(np.linalg.norm(off, axis=1).max())


def rigid_transform(source, target) -> Tuple[np.ndarray, np.ndarray]:
    """R, t minimising sum |R s_i + t - t_i|^2 (Kabsch/Umeyama without scale).

    Raises:
        DegenerateError: fewer than 3 pairs, mismatched lengths, or collinear points.
    """
    src = np.asarray(source, dtype=float).reshape(-1, 3)
    dst = np.asarray(target, dtype=float).reshape(-1, 3)
    if len(src) != len(dst):
        raise DegenerateError(f"{len(src)} source points but {len(dst)} target points")
    if len(src) < 3:
        raise DegenerateError(f"need >= 3 point pairs, got {len(src)}")
    check_point_spread(src, 0.0, 1e-6)
    mu_s, mu_d = src.mean(axis=0), dst.mean(axis=0)
    covariance = (dst - mu_d).T @ (src - mu_s)
    u, _, vt = np.linalg.svd(covariance)
    # The sign fix picks a rotation, never a reflection (Umeyama 1991, eq. 43).
    d = np.diag([1.0, 1.0, np.sign(np.linalg.det(u @ vt)) or 1.0])
    rotation = u @ d @ vt
    return rotation, mu_d - rotation @ mu_s


def rotation_angle_deg(r_a, r_b) -> float:
    """Angle [deg] of the rotation taking ``r_a`` to ``r_b``."""
    cos = (np.trace(np.asarray(r_a).T @ np.asarray(r_b)) - 1.0) / 2.0
    return math.degrees(math.acos(max(-1.0, min(1.0, cos))))


@dataclass(frozen=True)
class Pose:
    """A rigid transform T_parent_child: translation [m] and quaternion (x, y, z, w)."""

    translation: Tuple[float, float, float]
    rotation: Tuple[float, float, float, float]

    def matrix(self) -> np.ndarray:
        return matrix_from_quaternion(self.rotation)

    def inverse_apply(self, point) -> np.ndarray:
        """Coordinates in the child frame of ``point`` given in the parent frame."""
        return self.matrix().T @ (np.asarray(point, dtype=float) - np.asarray(self.translation))


@dataclass(frozen=True)
class CalibrationResult:
    """T_ee_camera and how well it fits the point pairs."""

    pose: Pose
    residuals_mm: Tuple[float, ...]

    @property
    def rms_residual_mm(self) -> float:
        return float(np.sqrt(np.mean(np.square(self.residuals_mm))))


def solve_ee_to_camera(world_points: Sequence, ee_poses: Sequence[Pose], camera_points: Sequence,
                       min_distance_m: float = 0.05, min_line_distance_m: float = 0.02) -> CalibrationResult:
    """ee_link -> camera_link from N >= 3 points seen both ways.

    ``world_points[i]`` is point i touched by the tool tip (phase 1, world frame);
    ``camera_points[i]`` the same point clicked in the cloud (phase 2, camera frame) while the arm
    was at ``ee_poses[i]`` (T_world_ee). Each pair gives p_ee = inv(T_world_ee) p_world = T_ee_cam
    p_cam, so the arm may move between clicks.

    Raises:
        DegenerateError: mismatched counts, fewer than 3 points, too close or collinear.
    """
    if not len(world_points) == len(ee_poses) == len(camera_points):
        raise DegenerateError(f"{len(world_points)} tool points, {len(ee_poses)} arm poses and "
                              f"{len(camera_points)} camera points: counts must match")
    check_point_spread(camera_points, min_distance_m, min_line_distance_m)
    ee_points = np.array([pose.inverse_apply(p) for pose, p in zip(ee_poses, world_points)])
    check_point_spread(ee_points, min_distance_m, min_line_distance_m)
    cam = np.asarray(camera_points, dtype=float).reshape(-1, 3)
    rotation, translation = rigid_transform(cam, ee_points)
    residuals = np.linalg.norm(cam @ rotation.T + translation - ee_points, axis=1) * 1000.0
    pose = Pose(tuple(float(v) for v in translation), quaternion_from_matrix(rotation))
    return CalibrationResult(pose, tuple(float(r) for r in residuals))
