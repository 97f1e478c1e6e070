"""YAML files of the three phases (ROS-free). Lengths in metres, quaternions (x, y, z, w).

Phase 1, tool points (world frame)::

    world_frame: world
    tip_frame: ee_link
    points: [[x, y, z], ...]

Phase 2, camera points, each with the arm pose when it was clicked::

    world_frame: world
    ee_frame: ee_link
    camera_frame: camera_link
    points:
      - camera: [x, y, z]                       # in camera_frame
        ee_pose: {translation: [x, y, z], rotation: [x, y, z, w]}   # T_world_ee

Phase 3, calibration (what publish_calibration loads)::

    parent_frame: ee_link
    child_frame: camera_link
    translation: [x, y, z]
    rotation: [x, y, z, w]
    rpy: [r, p, y]             # [rad], for reading only
    residuals_mm: [...]
    rms_residual_mm: ...
"""
from dataclasses import dataclass, field
import math
import os
from typing import List, Tuple

import yaml
from scd_common.atomic_io import write_atomic
from scd_common.rotations import rpy_from_matrix

from .solver import CalibrationResult, Pose


class FileFormatError(ValueError):
    """A calibration file is missing, unreadable or malformed; the message names the file."""


def _vec(value, n, what):
    try:
        items = [float(v) for v in value]
    except (TypeError, ValueError):
        raise FileFormatError(f"{what} must be a list of {n} numbers, got {value!r}") from None
    if len(items) != n or not all(math.isfinite(v) for v in items):
        raise FileFormatError(f"{what} must be {n} finite numbers, got {value!r}")
    return tuple(items)


def _read(path):
    try:
        with open(path, "r", encoding="utf-8") as stream:
            data = yaml.safe_load(stream)
    except OSError as err:
        raise FileFormatError(f"{path}: cannot read: {err.strerror}") from None
    except yaml.YAMLError as err:
        raise FileFormatError(f"{path}: not valid YAML: {err}") from None
    if not isinstance(data, dict):
        raise FileFormatError(f"{path}: expected a mapping at the top level")
    return data


def _write(path, data, header):
    directory = os.path.dirname(os.path.abspath(path))
    try:
        os.makedirs(directory, exist_ok=True)
        # Atomic: readers (publish_calibration polls) never see half a file, a crash keeps the old one.
        write_atomic(path, header + yaml.safe_dump(data, default_flow_style=None, sort_keys=False))
    except OSError as err:
        raise FileFormatError(f"{path}: cannot write: {err.strerror}") from None


def _points(data, path, of):
    """The file's non-empty ``points`` list (each entry ``of`` what the message says)."""
    points = data.get("points")
    if not isinstance(points, list) or not points:
        raise FileFormatError(f"{path}: 'points' must be a non-empty list{of}")
    return points


def _pose_dict(pose: Pose):
    return {"translation": [round(float(v), 6) for v in pose.translation],
            "rotation": [round(float(v), 8) for v in pose.rotation]}


def _pose(data, what):
    if not isinstance(data, dict):
        raise FileFormatError(f"{what} must be a mapping with translation and rotation")
    rotation = _vec(data.get("rotation"), 4, f"{what}.rotation")
    if abs(math.sqrt(sum(v * v for v in rotation)) - 1.0) > 1e-3:
        raise FileFormatError(f"{what}.rotation must be a unit quaternion (x, y, z, w), got {list(rotation)}")
    return Pose(_vec(data.get("translation"), 3, f"{what}.translation"), rotation)


@dataclass
class ToolPoints:
    """Phase 1 result: tool-tip positions in ``world_frame``."""

    points: List[Tuple[float, float, float]] = field(default_factory=list)
    world_frame: str = "world"
    tip_frame: str = "ee_link"

    def save(self, path):
        _write(path, {"world_frame": self.world_frame, "tip_frame": self.tip_frame,
                      "points": [[round(float(v), 6) for v in p] for p in self.points]},
               "# Phase 1: tool-tip positions touched on the reference plane [m, world frame].\n")

    @classmethod
    def load(cls, path):
        data = _read(path)
        points = _points(data, path, " of [x, y, z]")
        return cls([_vec(p, 3, f"{path}: points[{i}]") for i, p in enumerate(points)],
                   str(data.get("world_frame", "world")), str(data.get("tip_frame", "ee_link")))


@dataclass
class CameraPoints:
    """Phase 2 result: the same points in ``camera_frame``, each with T_world_ee at its click."""

    camera: List[Tuple[float, float, float]] = field(default_factory=list)
    ee_poses: List[Pose] = field(default_factory=list)
    world_frame: str = "world"
    ee_frame: str = "ee_link"
    camera_frame: str = "camera_link"

    def save(self, path):
        entries = [{"camera": [round(float(v), 6) for v in c], "ee_pose": _pose_dict(p)}
                   for c, p in zip(self.camera, self.ee_poses)]
        _write(path, {"world_frame": self.world_frame, "ee_frame": self.ee_frame,
                      "camera_frame": self.camera_frame, "points": entries},
               "# Phase 2: the same points clicked in the cloud [m, camera frame] + arm pose at each click.\n")

    @classmethod
    def load(cls, path):
        data = _read(path)
        entries = _points(data, path, "")
        result = cls(world_frame=str(data.get("world_frame", "world")), ee_frame=str(data.get("ee_frame", "ee_link")),
                     camera_frame=str(data.get("camera_frame", "camera_link")))
        for i, entry in enumerate(entries):
            if not isinstance(entry, dict):
                raise FileFormatError(f"{path}: points[{i}] must be a mapping with camera and ee_pose")
            result.camera.append(_vec(entry.get("camera"), 3, f"{path}: points[{i}].camera"))
            result.ee_poses.append(_pose(entry.get("ee_pose"), f"{path}: points[{i}].ee_pose"))
        return result


@dataclass
class Calibration:
    """Phase 3 result: T_parent_child (ee_link -> camera_link)."""

    pose: Pose
    parent_frame: str = "ee_link"
    child_frame: str = "camera_link"
    residuals_mm: Tuple[float, ...] = ()

    @classmethod
    def from_result(cls, result: CalibrationResult, parent_frame, child_frame):
        return cls(result.pose, parent_frame, child_frame, result.residuals_mm)

    def save(self, path):
        rpy = rpy_from_matrix(self.pose.matrix())
        rms = math.sqrt(sum(r * r for r in self.residuals_mm) / len(self.residuals_mm)) if self.residuals_mm else 0.0
        data = {"parent_frame": self.parent_frame, "child_frame": self.child_frame,
                **_pose_dict(self.pose), "rpy": [round(float(v), 6) for v in rpy],
                "residuals_mm": [round(float(r), 3) for r in self.residuals_mm],
                "rms_residual_mm": round(float(rms), 3)}
        _write(path, data, "# Phase 3: ee_link -> camera_link, loaded by publish_calibration at start.\n"
                           "# translation [m], rotation quaternion (x, y, z, w), rpy [rad] for reading only.\n")

    @classmethod
    def load(cls, path):
        data = _read(path)
        for key in ("parent_frame", "child_frame"):
            if not isinstance(data.get(key), str) or not data[key]:
                raise FileFormatError(f"{path}: {key} must be a non-empty string")
        pose = _pose(data, path)
        residuals = tuple(float(r) for r in data.get("residuals_mm") or ())
        return cls(pose, data["parent_frame"], data["child_frame"], residuals)
