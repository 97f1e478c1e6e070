"""World Model -> scenario_sim scene YAML, with edits."""

import math

import pytest
import yaml

from wm_json_bridge.cli import scene_main
from wm_json_bridge.model import WorldModel
from wm_json_bridge.scene import parse_edits, world_model_to_scene


def objects_by_id(scene):
    return {o["id"]: o for o in scene["objects"]}


def test_rack_geometry_is_rebuilt_from_its_levels(example_path):
    scene, _ = world_model_to_scene(WorldModel.load(example_path))
    rack = objects_by_id(scene)["rack_r1"]
    assert rack["pose"]["position"] == pytest.approx([0.0, 0.0, 0.0])  # footprint centre
    geo = rack["rack"]
    assert geo["level_heights_m"] == pytest.approx([0.35, 0.85])
    assert geo["slope_height_m"] == pytest.approx(1.45, abs=1e-6)
    assert geo["slope_angle_deg"] == pytest.approx(8.0, abs=1e-3)
    assert (geo["length_m"], geo["depth_m"], geo["height_m"]) == (2.0, 1.2, 2.0)


def test_objects_get_their_bottom_face_centre_and_degrees(example_path):
    model = WorldModel.load(example_path)
    objs = objects_by_id(world_model_to_scene(model)[0])
    b1 = objs["box_b1"]
    assert b1["type"] == "small_box" and b1["model"] == "06432_large"
    assert b1["pose"]["position"] == pytest.approx([-0.6, -0.322, 0.35])
    assert b1["size"] == pytest.approx([0.594, 0.396, 0.314])
    p3 = objs["pallet_p3"]  # floor area yawed 180 deg, pallet yawed 0.05 rad inside it
    yaw = p3["pose"]["rpy_deg"][2]
    assert math.cos(math.radians(yaw)) == pytest.approx(math.cos(math.pi + 0.05))
    assert p3["pose"]["position"][2] == pytest.approx(0.0, abs=1e-9)
    assert "rack_r1_l0" not in objs and "floor_f1" not in objs  # structure is not rendered


def test_remove_move_and_add_edits(example_path):
    model = WorldModel.load(example_path)
    edits = parse_edits(["box_b3"], ["box_b1:0.1,0,0"], ["box_x:ANC20:0.6,-0.3,0.85:90"])
    objs = objects_by_id(world_model_to_scene(model, edits)[0])
    assert "box_b3" not in objs
    assert objs["box_b1"]["pose"]["position"] == pytest.approx([-0.5, -0.322, 0.35])
    assert objs["box_x"]["pose"] == {"position": [0.6, -0.3, 0.85], "rpy_deg": [0.0, 0.0, 90.0]}
    assert "box_b3" in model.nodes  # the model itself is not edited


def test_removing_a_rack_removes_what_is_on_it(example_path):
    edits = parse_edits(["rack_r2"], [], [])
    objs = objects_by_id(world_model_to_scene(WorldModel.load(example_path), edits)[0])
    assert not {"rack_r2", "box_b6", "box_b7", "box_b8"} & set(objs)


@pytest.mark.parametrize(
    "remove, move, add",
    [
        (["nope"], [], []),
        ([], ["nope:0,0,0"], []),
        ([], [], ["box_b1:ANC20:0,0,0"]),
        ([], [], ["x:ANC20:0,0"]),
        ([], ["box_b1:1,2"], []),
    ],
)
def test_bad_edits_raise_clear_errors(example_path, remove, move, add):
    with pytest.raises(ValueError):
        world_model_to_scene(WorldModel.load(example_path), parse_edits(remove, move, add))


def test_cli_writes_scene_yaml(tmp_path, example_path):
    out = tmp_path / "scene.yaml"
    assert (
        scene_main(
            [
                example_path,
                "-o",
                str(out),
                "--remove",
                "box_b2",
                "--add-box",
                "box_new:0.3x0.2x0.1:1,-0.3,0.35",
            ]
        )
        == 0
    )
    doc = yaml.safe_load(out.read_text())
    assert doc["frame_id"] == "world"
    ids = [o["id"] for o in doc["objects"]]
    assert "box_b2" not in ids and "box_new" in ids
    new = objects_by_id(doc)["box_new"]
    assert new["size"] == [0.3, 0.2, 0.1]
    assert "removed box_b2" in out.read_text().splitlines()[0]
