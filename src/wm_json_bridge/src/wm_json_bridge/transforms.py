"""Rigid transforms as 4x4 homogeneous matrices, REP 103 conventions.

Angles are fixed-axis roll, pitch, yaw [rad], the same convention as URDF origins and tf:
``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``. A node's transform maps points from its own frame into
its parent's frame, so a world pose is the product of the transforms from the root downwards.
"""

import math

import numpy as np


def rotation_from_rpy(rpy):
    """Rotation matrix (3x3) of fixed-axis roll, pitch, yaw [rad]."""
    roll, pitch, yaw = (float(a) for a in rpy)
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def rpy_from_rotation(rot):
    """Fixed-axis roll, pitch, yaw [rad] of a rotation matrix (inverse of rotation_from_rpy).

    At gimbal lock (pitch = +-pi/2) roll is set to 0 and yaw absorbs the rotation.
    """
    rot = np.asarray(rot, dtype=float)
    sp = -rot[2, 0]
    sp = max(-1.0, min(1.0, sp))
    pitch = math.asin(sp)
    if abs(sp) < 1.0 - 1e-12:
        roll = math.atan2(rot[2, 1], rot[2, 2])
        yaw = math.atan2(rot[1, 0], rot[0, 0])
    else:
        roll = 0.0
        yaw = math.atan2(-rot[0, 1], rot[1, 1])
    return [roll, pitch, yaw]


def make_transform(xyz, rpy):
    """4x4 transform from a translation [m] and roll, pitch, yaw [rad]."""
    tf = np.eye(4)
    tf[:3, :3] = rotation_from_rpy(rpy)
    tf[:3, 3] = [float(v) for v in xyz]
    return tf


def invert(tf):
    """Inverse of a rigid 4x4 transform (no general matrix inversion: R^T, -R^T t)."""
    inv = np.eye(4)
    rot_t = tf[:3, :3].T
    inv[:3, :3] = rot_t
    inv[:3, 3] = -rot_t @ tf[:3, 3]
    return inv


def apply(tf, points):
    """Transforms an (N, 3) array (or one 3-vector) of points [m] by a 4x4 transform."""
    pts = np.asarray(points, dtype=float)
    return pts @ tf[:3, :3].T + tf[:3, 3]


def is_axis_aligned(rot, tol=1e-6):
    """True when a rotation only permutes/flips axes (every entry is 0 or +-1 within tol).

    Axis-aligned boxes stay exact boxes under such rotations; under any other rotation their
    axis-aligned bounds grow.
    """
    a = np.abs(np.asarray(rot, dtype=float))
    return bool(np.all((a < tol) | (np.abs(a - 1.0) < tol)))
