"""YAML files of the three phases: round trips, phase 3 CLI, clear errors."""
import argparse
import errno
import os
import stat

import numpy as np
import pytest
import yaml

from camera_calibration_3pt.files import CameraPoints, Calibration, FileFormatError, ToolPoints
from camera_calibration_3pt.phase3_main import run
from camera_calibration_3pt.solver import Pose, rotation_angle_deg
from scd_common.rotations import matrix_from_quaternion, quaternion_from_matrix
from scd_common.testing.files import load_error

TRUE = Pose((0.05, -0.02, 0.08), quaternion_from_matrix(matrix_from_quaternion((0.1, -0.7, 0.2, 0.6))))
ARM = Pose((0.4, 0.1, 1.2), quaternion_from_matrix(matrix_from_quaternion((0.0, 0.9, 0.1, 0.3))))
WORLD = [(0.5, -0.2, 0.8), (0.85, -0.18, 0.8), (0.55, 0.1, 0.8)]


def _write_inputs(tmp_path):
    tool, cam = str(tmp_path / "tool.yaml"), str(tmp_path / "cam.yaml")
    ToolPoints(WORLD).save(tool)
    camera = [tuple(TRUE.inverse_apply(ARM.inverse_apply(p))) for p in WORLD]
    CameraPoints(camera, [ARM] * 3).save(cam)
    return tool, cam


def test_tool_and_camera_points_round_trip(tmp_path):
    tool, cam = _write_inputs(tmp_path)
    assert ToolPoints.load(tool).points == [tuple(map(float, p)) for p in WORLD]
    loaded = CameraPoints.load(cam)
    assert len(loaded.camera) == 3 and loaded.ee_poses[0].translation == pytest.approx(ARM.translation)
    assert loaded.camera_frame == "camera_link"


def test_phase3_writes_a_calibration_that_loads_back(tmp_path):
    tool, cam = _write_inputs(tmp_path)
    out = str(tmp_path / "calibration.yaml")
    args = argparse.Namespace(tool_points=tool, camera_points=cam, output=out,
                              min_point_distance_m=0.05, min_line_distance_m=0.02)
    run(args, out=open("/dev/null", "w"))
    loaded = Calibration.load(out)
    assert (loaded.parent_frame, loaded.child_frame) == ("ee_link", "camera_link")
    assert np.allclose(loaded.pose.translation, TRUE.translation, atol=1e-5)
    assert rotation_angle_deg(loaded.pose.matrix(), TRUE.matrix()) < 0.01
    raw = yaml.safe_load(open(out))
    assert raw["rms_residual_mm"] < 0.01 and len(raw["residuals_mm"]) == 3


def test_failed_save_keeps_the_old_file_and_leaves_no_temporary(tmp_path, monkeypatch):
    path = tmp_path / "tool.yaml"
    ToolPoints(WORLD).save(str(path))
    before = path.read_text()
    assert stat.S_IMODE(path.stat().st_mode) == 0o644  # other users' nodes load it

    def failing_replace(src, dst):
        raise OSError(errno.EIO, "Input/output error")

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(FileFormatError, match="cannot write"):
        ToolPoints(WORLD[:2] + [(0.0, 0.0, 0.0)]).save(str(path))
    assert path.read_text() == before
    assert os.listdir(tmp_path) == ["tool.yaml"]


@pytest.mark.parametrize("content,message", [
    ("points: []\n", "non-empty list"),
    ("points: [[0, 0]]\n", "3 finite numbers"),
    ("- 1\n", "mapping at the top level"),
    ("points: [[0, 0, 0\n", "not valid YAML"),
])
def test_bad_tool_points_file_gives_clear_error(tmp_path, content, message):
    load_error(ToolPoints.load, tmp_path / "bad.yaml", content, FileFormatError, message)


def test_bad_calibration_file_gives_clear_error(tmp_path):
    path = tmp_path / "calibration.yaml"
    load_error(Calibration.load, path,
               "parent_frame: ee_link\nchild_frame: camera_link\ntranslation: [0, 0, 0]\nrotation: [0, 0, 0, 2]\n",
               FileFormatError, "unit quaternion")
    load_error(Calibration.load, path, "child_frame: camera_link\ntranslation: [0, 0, 0]\nrotation: [0, 0, 0, 1]\n",
               FileFormatError, "parent_frame")
    with pytest.raises(FileFormatError, match="cannot read"):
        Calibration.load(str(tmp_path / "missing.yaml"))


def test_shipped_example_calibration_loads():
    import os
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")
    calibration = Calibration.load(os.path.join(root, "config", "calibration_example.yaml"))
    assert calibration.parent_frame == "ee_link"
