"""Rotations and rigid 4x4 transforms, REP 103 conventions, on scipy's ``Rotation``.

Angles are fixed-axis roll, pitch, yaw [rad], as URDF origins and tf use:
``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``. Quaternions are (x, y, z, w) as in geometry_msgs. A
transform ``T_a_b`` maps coordinates in frame b to frame a (``p_a = R p_b + t``).
"""
from typing import Tuple
import warnings

import numpy as np
from scipy.spatial.transform import Rotation


def matrix_from_rpy(rpy) -> np.ndarray:
    """3x3 rotation of fixed-axis roll, pitch, yaw [rad]."""
    # Lower-case "xyz" is scipy's extrinsic (fixed-axis) order: roll about x is applied first.
    return Rotation.from_euler("xyz", [float(a) for a in rpy]).as_matrix()


def rpy_from_matrix(rot) -> Tuple[float, float, float]:
    """Fixed-axis roll, pitch, yaw [rad] of a rotation matrix (inverse of matrix_from_rpy).

    At gimbal lock (pitch = +-pi/2) roll is 0 and yaw carries the whole rotation about z.
    """
    with warnings.catch_warnings():
        # scipy warns at gimbal lock; the docstring's convention is the answer it gives there.
        warnings.simplefilter("ignore", UserWarning)
        # Intrinsic Z-Y'-X'' is the same rotation as extrinsic x-y-z; scipy zeroes its third
        # angle at gimbal lock, which here is roll.
        yaw, pitch, roll = Rotation.from_matrix(np.asarray(rot, dtype=float)).as_euler("ZYX")
    return float(roll), float(pitch), float(yaw)


def matrix_from_quaternion(q) -> np.ndarray:
    """3x3 rotation of a quaternion (x, y, z, w); normalised first.

    Raises:
        ValueError: zero-length or non-finite quaternion.
    """
    q = np.asarray(q, dtype=float).reshape(4)
    norm = np.linalg.norm(q)
    if not np.isfinite(norm) or norm == 0.0:
        raise ValueError(f"zero-length or non-finite quaternion {q.tolist()}")
    return Rotation.from_quat(q / norm).as_matrix()


def quaternion_from_matrix(rot) -> Tuple[float, float, float, float]:
    """Unit quaternion (x, y, z, w) with w >= 0 of a rotation matrix."""
    q = Rotation.from_matrix(np.asarray(rot, dtype=float)).as_quat()
    # q and -q are the same rotation; one sign keeps files and messages comparable.
    if q[3] < 0:
        q = -q
    return tuple(float(v) for v in q)


def make_transform(rotation=None, translation=None) -> np.ndarray:
    """4x4 transform from a 3x3 rotation (default identity) and a translation [m] (default 0)."""
    tf = np.eye(4)
    if rotation is not None:
        tf[:3, :3] = rotation
    if translation is not None:
        tf[:3, 3] = [float(v) for v in translation]
    return tf


def transform_from_xyz_rpy(xyz, rpy) -> np.ndarray:
    """4x4 transform of a translation [m] and fixed-axis roll, pitch, yaw [rad] (a URDF origin)."""
    return make_transform(matrix_from_rpy(rpy), xyz)


def invert_transform(tf) -> np.ndarray:
    """Inverse of a rigid 4x4 transform (R^T, -R^T t: no general matrix inversion)."""
    tf = np.asarray(tf, dtype=float)
    inv = np.eye(4)
    rot_t = tf[:3, :3].T
    inv[:3, :3] = rot_t
    inv[:3, 3] = -rot_t @ tf[:3, 3]
    return inv


def apply_transform(tf, points) -> np.ndarray:
    """Transform an (N, 3) array (or one 3-vector) of points [m] by a 4x4 transform."""
    pts = np.asarray(points, dtype=float)
    tf = np.asarray(tf, dtype=float)
    return pts @ tf[:3, :3].T + tf[:3, 3]


def is_axis_aligned(rot, tol: float = 1e-6) -> bool:
    """True when a rotation only permutes/flips axes (every entry is 0 or +-1 within tol).

    Axis-aligned boxes stay exact boxes under such rotations; under any other their bounds grow.
    """
    a = np.abs(np.asarray(rot, dtype=float))
    return bool(np.all((a < tol) | (np.abs(a - 1.0) < tol)))
