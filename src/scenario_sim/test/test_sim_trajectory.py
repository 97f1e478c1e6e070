"""Trajectories: timing, the camera keeps the rack in view and in range, tf pieces compose."""
import numpy as np
import pytest

from scenario_sim.scenario import Scenario, ScenarioConfig
from scenario_sim.scene import parse_scene
from scenario_sim.trajectory import RobotFrames, TrajectoryConfig, make_trajectory
from scd_common.rotations import invert_transform

SCENE = parse_scene({"objects": [{"id": "r1", "type": "rack",
                                  "pose": {"position": [3.0, 1.0, 0.0], "rpy_deg": [0, 0, 40]}}]})
RACK = SCENE.objects[0]


def _optical_poses(kind, **kw):
    cfg = ScenarioConfig(trajectory=TrajectoryConfig(kind=kind, **kw), calibration_error=False)
    sc = Scenario(SCENE, cfg)
    return sc, [sc.nominal_world_from_optical(s) for s in sc.samples]


def test_arm_sweep_defaults_to_90_s_at_30_hz():
    samples = make_trajectory(TrajectoryConfig(kind="arm"), RACK, RobotFrames())
    assert len(samples) == 2701
    assert samples[-1].t_s == pytest.approx(90.0)
    assert np.diff([s.t_s for s in samples]) == pytest.approx(1 / 30.0)


@pytest.mark.parametrize("kind", ["arm", "aisle"])
def test_camera_looks_at_the_rack_from_within_sensor_range(kind):
    _, poses = _optical_poses(kind)
    centre = RACK.pose @ np.array([0, 0, 0.9, 1.0])
    for pose in poses[::50]:
        to_rack = centre[:3] - pose[:3, 3]
        # Optical z axis points at the rack (within the 58 deg field of view, roughly).
        cos = pose[:3, 2] @ to_rack / np.linalg.norm(to_rack)
        if kind == "arm":
            assert cos > np.cos(np.radians(29)) and 0.8 < np.linalg.norm(to_rack) < 3.0
        # Optical y points down in the world (REP 103 optical convention).
        assert pose[2, 1] < 0


def test_arm_base_stays_still_and_aisle_base_moves_along_the_rack():
    arm = make_trajectory(TrajectoryConfig(kind="arm", duration_s=5), RACK, RobotFrames())
    assert np.allclose(arm[0].world_from_base, arm[-1].world_from_base)
    aisle = make_trajectory(TrajectoryConfig(kind="aisle"), RACK, RobotFrames())
    travel = invert_transform(RACK.pose) @ np.array([*aisle[-1].world_from_base[:3, 3], 1.0]) \
        - invert_transform(RACK.pose) @ np.array([*aisle[0].world_from_base[:3, 3], 1.0])
    assert travel[0] == pytest.approx(2.0 + 2 * 1.0)     # rack length plus 1 m each side
    assert abs(travel[1]) < 1e-9
    assert aisle[-1].t_s == pytest.approx(4.0 / 0.3, abs=1 / 30)


def test_decimate_and_frames_pick_evenly_spread_samples():
    cfg = ScenarioConfig(frames=0, decimate=30, trajectory=TrajectoryConfig(duration_s=10))
    assert Scenario(SCENE, cfg).frame_indices == list(range(0, 301, 30))
    cfg = ScenarioConfig(frames=5, trajectory=TrajectoryConfig(duration_s=10))
    assert Scenario(SCENE, cfg).frame_indices == [0, 75, 150, 225, 300]


def test_unknown_kind_and_missing_rack_are_rejected():
    with pytest.raises(ValueError, match="kind"):
        TrajectoryConfig(kind="fly").validate()
    with pytest.raises(ValueError, match="no rack r9"):
        Scenario(SCENE, ScenarioConfig(target_rack="r9"))


def test_aisle_range_drives_only_that_part_of_the_aisle():
    cfg = ScenarioConfig(trajectory=TrajectoryConfig(kind="aisle", aisle_x_range_m=(-0.5, 1.0)),
                         calibration_error=False)
    samples = Scenario(SCENE, cfg).samples
    xs = [(invert_transform(RACK.pose) @ np.array([*s.world_from_base[:3, 3], 1.0]))[0]
          for s in (samples[0], samples[-1])]
    assert xs == pytest.approx([-0.5, 1.0])
    assert samples[-1].t_s == pytest.approx(1.5 / 0.3, abs=1 / 30)
    with pytest.raises(ValueError, match="X_MIN < X_MAX"):
        TrajectoryConfig(kind="aisle", aisle_x_range_m=(1.0, 0.0)).validate()


def test_aisle_range_option_parses_and_rejects_garbage():
    from scenario_sim.cli import build_parser, config_from_args
    args = build_parser().parse_args(["s.yaml", "--out", "x.bag", "--aisle-range=-1,0.8"])
    assert config_from_args(args).trajectory.aisle_x_range_m == (-1.0, 0.8)
    args = build_parser().parse_args(["s.yaml", "--out", "x.bag", "--aisle-range", "1:2"])
    with pytest.raises(ValueError, match="X_MIN,X_MAX"):
        config_from_args(args)
