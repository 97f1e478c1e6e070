"""Camera and object poses as 4x4 numpy matrices, REP 103 conventions (fixed-axis roll, pitch, yaw).

Rotation maths and generic transforms live in scd_common.rotations.
"""
import numpy as np
from scd_common.rotations import make_transform, matrix_from_rpy


def pose_to_transform(position, rpy_deg):
    """4x4 transform of a position [m] and fixed-axis roll, pitch, yaw [deg]."""
    return make_transform(matrix_from_rpy(np.radians(rpy_deg)), np.asarray(position, dtype=float))


def look_at_optical(position, target, up=(0.0, 0.0, 1.0)):
    """Pose of an optical frame (z forward, x right, y down) at position [m] looking at target.

    Raises ValueError when target equals position or the view direction is parallel to up.
    """
    position = np.asarray(position, dtype=float)
    z = np.asarray(target, dtype=float) - position
    if np.linalg.norm(z) < 1e-9:
        raise ValueError("look_at_optical: target equals position")
    z /= np.linalg.norm(z)
    x = np.cross(z, up)
    if np.linalg.norm(x) < 1e-6:
        raise ValueError("look_at_optical: view direction parallel to up")
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return make_transform(np.column_stack([x, y, z]), position)
