"""scd_common.rotations: REP 103 angle conventions, quaternion sign, gimbal lock, rigid transforms."""
import math
import warnings

import numpy as np
import pytest

from scd_common import rotations as rot


def _hand_rpy(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll), written out to check scipy's order against."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def test_rpy_is_fixed_axis_roll_then_pitch_then_yaw():
    r = rot.matrix_from_rpy([math.pi / 2, 0, math.pi / 2])
    np.testing.assert_allclose(r @ [0, 1, 0], [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(r @ [1, 0, 0], [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(rot.matrix_from_rpy([0.3, -0.7, 2.5]), _hand_rpy(0.3, -0.7, 2.5), atol=1e-12)


@pytest.mark.parametrize("rpy", [(0.3, -0.7, 2.5), (-3.0, 1.2, -0.1), (0.0, 0.0, 0.0)])
def test_rpy_round_trip(rpy):
    out = rot.rpy_from_matrix(rot.matrix_from_rpy(rpy))
    np.testing.assert_allclose(out, rpy, atol=1e-12)
    assert all(type(a) is float for a in out)


@pytest.mark.parametrize("pitch", [math.pi / 2, -math.pi / 2])
def test_gimbal_lock_puts_the_rotation_in_yaw_without_a_warning(pitch):
    r = rot.matrix_from_rpy((0.3, pitch, 0.2))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        roll, pitch_out, yaw = rot.rpy_from_matrix(r)
    assert roll == 0.0 and pitch_out == pytest.approx(pitch)
    # asin loses half the digits at +-1 (hand-written maths did too): 1e-7, not 1e-12.
    np.testing.assert_allclose(rot.matrix_from_rpy((roll, pitch_out, yaw)), r, atol=1e-7)


@pytest.mark.parametrize("seed", range(5))
def test_quaternion_round_trip_with_w_non_negative(seed):
    q = np.random.default_rng(seed).normal(size=4)
    r = rot.matrix_from_quaternion(q * 3.0)  # not unit: normalised first
    out = rot.quaternion_from_matrix(r)
    assert out[3] >= 0.0 and np.linalg.norm(out) == pytest.approx(1.0)
    np.testing.assert_allclose(np.abs(np.dot(out, q / np.linalg.norm(q))), 1.0, atol=1e-9)
    np.testing.assert_allclose(rot.matrix_from_quaternion(out), r, atol=1e-9)


def test_quaternion_is_x_y_z_w():
    # 90 deg about z: x goes to y.
    r = rot.matrix_from_quaternion((0.0, 0.0, math.sqrt(0.5), math.sqrt(0.5)))
    np.testing.assert_allclose(r @ [1, 0, 0], [0, 1, 0], atol=1e-12)


@pytest.mark.parametrize("q", [(0, 0, 0, 0), (0, math.nan, 0, 1)])
def test_bad_quaternions_are_refused(q):
    with pytest.raises(ValueError, match="quaternion"):
        rot.matrix_from_quaternion(q)


def test_transform_invert_and_apply():
    tf = rot.transform_from_xyz_rpy([1.0, 2.0, 0.5], [0.1, -0.2, 1.3])
    pts = np.array([[0.0, 0.0, 0.0], [1.0, -1.0, 2.0]])
    back = rot.apply_transform(rot.invert_transform(tf), rot.apply_transform(tf, pts))
    np.testing.assert_allclose(back, pts, atol=1e-12)
    np.testing.assert_allclose(rot.invert_transform(tf) @ tf, np.eye(4), atol=1e-12)
    np.testing.assert_allclose(rot.apply_transform(tf, [0, 0, 0]), [1.0, 2.0, 0.5])
    assert np.array_equal(rot.make_transform(), np.eye(4))


def test_axis_aligned_rotations_only_permute_axes():
    assert rot.is_axis_aligned(rot.matrix_from_rpy((0, 0, math.pi / 2)))
    assert rot.is_axis_aligned(rot.matrix_from_rpy((math.pi, 0, 0)))
    assert not rot.is_axis_aligned(rot.matrix_from_rpy((0, 0, 0.3)))
