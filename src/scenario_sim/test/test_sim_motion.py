"""Moving objects (motion.py, scene key `trajectory`): where they are when, and that a rendered
recording shows them there."""
import numpy as np
import pytest

from scenario_sim.motion import MotionError, MotionPath
from scenario_sim.scenario import Scenario, ScenarioConfig
from scenario_sim.scene import SceneError, parse_scene
from scenario_sim.trajectory import TrajectoryConfig

WALK = {"waypoints": [[4.0, -1.2, 0.0], [0.0, -1.2, 0.0], [0.0, -3.2, 0.0]], "speed_mps": 2.0,
        "start_s": 1.0}


def test_path_stands_walks_at_speed_and_stops_at_the_end():
    path = MotionPath(WALK["waypoints"], 2.0, 1.0)
    assert path.end_s == pytest.approx(1.0 + 6.0 / 2.0)
    assert path.position_at(0.0) == pytest.approx([4.0, -1.2, 0.0])      # waiting
    assert path.position_at(2.0) == pytest.approx([2.0, -1.2, 0.0])      # 2 m along the first leg
    assert path.position_at(3.5) == pytest.approx([0.0, -2.2, 0.0])      # round the corner
    assert path.position_at(100.0) == pytest.approx([0.0, -3.2, 0.0])    # stays at the last point
    assert path.offset_at(2.0)[:3, 3] == pytest.approx([-2.0, 0.0, 0.0])
    lo, hi = path.swept_bounds([0.25, 0.15, 0.85])
    assert lo == pytest.approx([-0.25, -3.35, 0.0])
    assert hi == pytest.approx([4.25, -1.05, 1.7])


@pytest.mark.parametrize("waypoints, speed, start", [
    ([[0, 0, 0]], 1.0, 0.0),                        # one point
    ([[0, 0, 0], [0, 0, 0]], 1.0, 0.0),             # no length
    ([[0, 0, 0], [1, 0, float("nan")]], 1.0, 0.0),  # not finite
    ([[0, 0, 0], [1, 0, 0]], 0.0, 0.0),             # no speed
    ([[0, 0, 0], [1, 0, 0]], 1.0, -1.0),            # before the recording
])
def test_bad_paths_are_refused(waypoints, speed, start):
    with pytest.raises(MotionError):
        MotionPath(waypoints, speed, start)


def _scene(walker):
    return parse_scene({"floor": False, "objects": [
        {"id": "r1", "type": "rack", "pose": {"position": [0.0, 0.0, 0.0]}},
        dict({"id": "walker", "type": "person"}, **walker)]})


def test_scene_key_moves_the_primitives_and_names_the_path_in_the_truth():
    scene = _scene({"trajectory": WALK})
    walker = scene.object("walker")
    assert walker.pose[:3, 3] == pytest.approx([4.0, -1.2, 0.0])
    static = scene.primitives()
    moved = scene.primitives_at(2.0)
    assert [p.object_id for p in moved] == [p.object_id for p in static]
    assert moved[-1].pose[:3, 3] - static[-1].pose[:3, 3] == pytest.approx([-2.0, 0.0, 0.0])
    assert all(np.array_equal(a.pose, b.pose) for a, b in zip(moved[:-1], static[:-1]))  # the rack stays
    truth = [o for o in scene.ground_truth() if o["id"] == "walker"][0]
    assert truth["trajectory"]["end_s"] == pytest.approx(4.0)


@pytest.mark.parametrize("walker, needle", [
    ({"trajectory": WALK, "pose": {"position": [0, 0, 0]}}, "not pose"),
    ({"trajectory": {"waypoints": [[0, 0, 0], [1, 0, 0]]}}, "speed_mps"),
    ({"trajectory": dict(WALK, pace=1)}, "unknown keys"),
    ({"trajectory": [1, 2]}, "mapping"),
])
def test_bad_trajectory_keys_name_the_object(walker, needle):
    with pytest.raises(SceneError) as e:
        _scene(walker)
    assert "walker" in str(e.value) and needle in str(e.value)


def test_rendered_frames_see_the_walker_only_where_it_is():
    # The camera drives along the rack (x -2 -> 2 in 2 s); the walker comes from x = 6, out of
    # view, and stops at x = 2 in front of the rack, 0.7 m before the camera's last pose.
    walk = {"waypoints": [[6.0, -1.2, 0.0], [2.0, -1.2, 0.0]], "speed_mps": 4.0, "start_s": 0.0}
    scenario = Scenario(_scene({"trajectory": walk}),
                        ScenarioConfig(frames=3, trajectory=TrajectoryConfig(kind="aisle", duration_s=2.0),
                                       calibration_error=False))
    near = []
    for k in scenario.frame_indices:
        depth = scenario.render(scenario.samples[k]).depth_mm
        near.append(int(((depth > 0) & (depth < 1000)).sum()))  # the rack face is 1.3 m away
    assert near[0] == 0 and near[-1] > 1000, near
