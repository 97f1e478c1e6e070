"""The calibration solver on known random transforms, with and without noise."""
import numpy as np
import pytest

from camera_calibration_3pt.solver import (DegenerateError, Pose, check_point_spread, rigid_transform,
                                           rotation_angle_deg, solve_ee_to_camera)
from scd_common.rotations import matrix_from_quaternion, quaternion_from_matrix


def random_rotation(rng):
    q = rng.normal(size=4)
    return matrix_from_quaternion(q / np.linalg.norm(q))


def random_pose(rng, reach_m=1.0):
    r = random_rotation(rng)
    return Pose(tuple(rng.uniform(-reach_m, reach_m, 3)), quaternion_from_matrix(r))


def apply(pose, p):
    return pose.matrix() @ np.asarray(p) + np.asarray(pose.translation)


def plane_points(rng, n):
    """n points on a 0.4 m box top, well spread (not collinear)."""
    base = np.array([[0.0, 0.0], [0.35, 0.02], [0.05, 0.3], [0.3, 0.28], [0.18, 0.15]])
    xy = base[:n] if n <= len(base) else rng.uniform(0, 0.4, (n, 2))
    return np.column_stack([xy + [0.5, -0.2], np.full(n, 0.8)])


def simulate(rng, n, noise_m=0.0, moving_arm=True):
    """World points, arm poses at each click, and clicks in the camera frame for a true T_ee_cam."""
    true = Pose(tuple(rng.uniform(-0.1, 0.1, 3)), quaternion_from_matrix(random_rotation(rng)))
    world = plane_points(rng, n)
    first = random_pose(rng)
    ee_poses = [random_pose(rng) if moving_arm else first for _ in range(n)]
    camera = []
    for pose, p in zip(ee_poses, world):
        p_ee = pose.inverse_apply(p)
        camera.append(true.inverse_apply(p_ee) + rng.normal(0, noise_m, 3))
    return true, world, ee_poses, np.array(camera)


@pytest.mark.parametrize("seed", range(20))
@pytest.mark.parametrize("n", [3, 5])
def test_recovers_random_transform_exactly_without_noise(seed, n):
    rng = np.random.default_rng(seed)
    true, world, ee_poses, camera = simulate(rng, n, moving_arm=bool(seed % 2))
    result = solve_ee_to_camera(world, ee_poses, camera)
    assert np.linalg.norm(np.subtract(result.pose.translation, true.translation)) < 1e-3   # 1 mm
    assert rotation_angle_deg(result.pose.matrix(), true.matrix()) < 0.1                  # 0.1 deg
    assert max(result.residuals_mm) < 1e-6


def test_residuals_report_the_noise_level():
    rng = np.random.default_rng(42)
    rms = []
    for _ in range(30):
        true, world, ee_poses, camera = simulate(rng, 5, noise_m=0.002)
        result = solve_ee_to_camera(world, ee_poses, camera)
        assert len(result.residuals_mm) == 5
        rms.append(result.rms_residual_mm)
        # 2 mm noise on 5 points spread over 0.4 m: the pose stays within 1 cm and 1 degree.
        assert np.linalg.norm(np.subtract(result.pose.translation, true.translation)) < 0.01
        assert rotation_angle_deg(result.pose.matrix(), true.matrix()) < 1.0
    # Least squares absorbs 6 of the 15 degrees of freedom: rms ~ 2 mm * sqrt(3) * sqrt(9/15).
    assert 1.5 < np.median(rms) < 4.0


def test_collinear_points_are_refused():
    line = [[0, 0, 0], [0.1, 0.1, 0], [0.3, 0.3, 0.0005]]
    with pytest.raises(DegenerateError, match="collinear"):
        check_point_spread(line)
    rng = np.random.default_rng(0)
    pose = random_pose(rng)
    with pytest.raises(DegenerateError, match="collinear"):
        solve_ee_to_camera([apply(pose, p) for p in line], [pose] * 3, line)


def test_too_close_points_are_refused():
    with pytest.raises(DegenerateError, match="points 1 and 3 are 10.0 mm apart"):
        check_point_spread([[0, 0, 0], [0.2, 0, 0], [0.01, 0, 0]])


def test_mismatched_counts_and_too_few_points_are_refused():
    with pytest.raises(DegenerateError, match="counts must match"):
        solve_ee_to_camera([[0, 0, 0]] * 3, [Pose((0, 0, 0), (0, 0, 0, 1))] * 2, [[0, 0, 0]] * 3)
    with pytest.raises(DegenerateError, match=">= 3"):
        rigid_transform([[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [1, 0, 0]])


def test_rigid_transform_never_returns_a_reflection():
    rng = np.random.default_rng(3)
    src = rng.uniform(-1, 1, (4, 3))
    mirrored = src * [1, 1, -1]
    rotation, _ = rigid_transform(src, mirrored)
    assert np.linalg.det(rotation) == pytest.approx(1.0)
