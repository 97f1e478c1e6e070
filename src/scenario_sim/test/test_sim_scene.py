"""Scene YAML parsing and the ground truth it yields."""
import numpy as np
import pytest

from scenario_sim import catalog
from scenario_sim.scene import SceneError, load_scene, parse_scene


def _rack(**geo):
    entry = {"id": "r1", "type": "rack", "pose": {"position": [1.0, 2.0, 0.0]}}
    if geo:
        entry["rack"] = geo
    return entry


def test_example_scene_parses_with_every_object(example_scene_path):
    scene = load_scene(example_scene_path)
    ids = [o.id for o in scene.objects]
    assert ids == ["rack_r1", "box_b1", "box_b2", "box_b3", "box_b4", "pallet_p1", "person_1"]
    assert scene.floor is not None


def test_box_on_rack_level_rests_on_the_shelf_top():
    scene = parse_scene({"objects": [
        _rack(level_heights_m=[0.4, 0.9]),
        {"id": "b", "type": "small_box", "model": "BNA20",
         "on_rack": {"rack": "r1", "level": 1, "x_m": 0.3, "y_m": -0.1}}]})
    gt = scene.ground_truth()[1]
    l, w, h = catalog.SMALL_BOXES_M["BNA20"]
    assert gt["size"] == pytest.approx([l, w, h])
    assert gt["pose"]["position"] == pytest.approx([1.3, 1.9, 0.9])
    assert gt["center"] == pytest.approx([1.3, 1.9, 0.9 + h / 2])
    assert gt["aabb"]["min"] == pytest.approx([1.3 - l / 2, 1.9 - w / 2, 0.9])
    assert gt["aabb"]["max"] == pytest.approx([1.3 + l / 2, 1.9 + w / 2, 0.9 + h])


def test_yaw_90_swaps_the_aabb_extents_of_a_pallet():
    scene = parse_scene({"objects": [
        {"id": "p", "type": "pallet", "model": "00081",
         "pose": {"position": [0, 0, 0], "rpy_deg": [0, 0, 90]}}]})
    gt = scene.ground_truth()[0]
    assert gt["aabb"]["min"] == pytest.approx([-0.4, -0.575, 0.0])
    assert gt["aabb"]["max"] == pytest.approx([0.4, 0.575, 0.73])


def test_box_on_slope_is_tilted_by_the_slope_angle():
    scene = parse_scene({"objects": [
        _rack(slope_angle_deg=10.0),
        {"id": "b", "type": "small_box", "model": "ANC20", "on_rack": {"rack": "r1",
                                                                       "level": "slope"}}]})
    gt = scene.ground_truth()[1]
    assert gt["pose"]["rpy_deg"] == pytest.approx([10.0, 0.0, 0.0])
    # The box bottom centre lies on the slope's top surface, above the front edge height.
    assert gt["pose"]["position"][2] > 1.45


def test_rack_has_posts_shelves_and_slope():
    scene = parse_scene({"objects": [_rack(length_m=2.0, level_heights_m=[0.3, 0.8, 1.2])]})
    parts = [p.part for p in scene.objects[0].primitives]
    assert sum(p.startswith("post_") for p in parts) == 6      # 3 along x at front and back
    assert sum(p.startswith("shelf_") for p in parts) == 3
    assert "slope" in parts
    assert all(p.material == "metal" for p in scene.objects[0].primitives)


def test_primitive_sizes_match_the_object_size():
    scene = parse_scene({"objects": [
        {"id": "o", "type": "obstacle", "size": [0.5, 0.6, 1.0],
         "pose": {"position": [3, 0, 0]}}]})
    prim = scene.objects[0].primitives[0]
    assert prim.half_extents_m == pytest.approx([0.25, 0.3, 0.5])
    assert prim.pose[:3, 3] == pytest.approx([3, 0, 0.5])


def test_floor_is_optional_and_has_its_top_at_zero():
    with_floor = parse_scene({"objects": [_rack()]})
    top = with_floor.floor.pose[2, 3] + with_floor.floor.half_extents_m[2]
    assert top == pytest.approx(0.0)
    assert parse_scene({"floor": False, "objects": [_rack()]}).floor is None


@pytest.mark.parametrize("objects, message", [
    ([{"id": "x", "type": "spaceship", "pose": {"position": [0, 0, 0]}}], "type must be"),
    ([{"id": "x", "type": "small_box", "model": "nope", "pose": {"position": [0, 0, 0]}}],
     "model 'nope' unknown"),
    ([{"id": "x", "type": "obstacle", "pose": {"position": [0, 0, 0]}}], "needs a size"),
    ([{"id": "x", "type": "person", "pose": {"position": [0, 0, 0]}},
      {"id": "x", "type": "person", "pose": {"position": [1, 0, 0]}}], "duplicate"),
    ([{"id": "bad id", "type": "person", "pose": {"position": [0, 0, 0]}}], "id must match"),
    ([{"id": "x", "type": "person"}], "exactly one of"),
    ([{"id": "x", "type": "person", "on_rack": {"rack": "r9"}}], "must name a rack"),
    ([_rack(), {"id": "b", "type": "small_box", "model": "BNA20",
                "on_rack": {"rack": "r1", "level": 7}}], "has levels"),
    ([{"id": "x", "type": "person", "pose": {"position": [0, 0]}}], "3 numbers"),
    ([{"id": "x", "type": "person", "on": {"rack": "r1"}}], "unknown keys"),
    ([_rack(level_heights_m=[2.5])], "outside"),
    ([_rack(colour="red")], "bad rack keys"),
])
def test_bad_scenes_are_rejected_with_a_clear_message(objects, message):
    with pytest.raises(SceneError, match=message):
        parse_scene({"objects": objects})


def test_yaml_on_key_pitfall_is_reported(tmp_path):
    # A bare 'on:' key is read by YAML 1.1 as True; the parser must say so, not crash.
    path = tmp_path / "s.yaml"
    path.write_text("objects:\n  - {id: b, type: person, on: {rack: r1}}\n")
    with pytest.raises(SceneError, match="use 'on_rack:'"):
        load_scene(str(path))


def test_non_world_frame_is_rejected():
    with pytest.raises(SceneError, match="frame_id"):
        parse_scene({"frame_id": "map", "objects": []})


def test_floor_not_in_ground_truth(example_scene_path):
    ids = [o["id"] for o in load_scene(example_scene_path).ground_truth()]
    assert "floor" not in ids
    assert np.all([len(o["aabb"]["min"]) == 3 for o in load_scene(example_scene_path)
                   .ground_truth()])


def test_every_scene_in_config_scenes_parses(example_scene_path):
    import glob
    import os
    paths = glob.glob(os.path.join(os.path.dirname(example_scene_path), "*.yaml"))
    assert len(paths) >= 3
    for path in paths:
        assert load_scene(path).objects, path
