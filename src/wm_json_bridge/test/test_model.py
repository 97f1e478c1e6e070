"""World Model schema validation (good and bad models) and world transforms/bounds."""

import json
import math

import numpy as np
import pytest
from scd_common import rotations

from wm_json_bridge.jsonfmt import dumps
from wm_json_bridge.model import WorldModel, WorldModelError
from wm_json_bridge.schema import WORLD_MODEL_SCHEMA

from conftest import node


def problems_of(doc):
    with pytest.raises(WorldModelError) as err:
        WorldModel.from_dict(doc)
    return "\n".join(err.value.problems)


def test_example_model_is_valid(example_path):
    model = WorldModel.load(example_path)
    assert model.frame_id == "world"
    assert len(model.of_type(["box"])) == 8
    assert len(model.of_type(["pallet"])) == 3


def test_tiny_model_is_valid_and_children_are_derived(tiny):
    model = WorldModel.from_dict(tiny)
    assert model.nodes["rack_a"].children == ["rack_a_l0"]
    assert model.root.id == "world"


def test_unknown_parent_is_named(tiny):
    tiny["nodes"][3]["parent"] = "no_such_level"
    assert "node 'box_1': unknown parent 'no_such_level'" in problems_of(tiny)


def test_duplicate_id_is_named(tiny):
    tiny["nodes"].append(node("box_1", "box", "rack_a_l0", size=(0.1, 0.1, 0.1)))
    assert "node 'box_1': duplicate id" in problems_of(tiny)


def test_parent_cycle_is_reported(tiny):
    tiny["nodes"].append(node("a", "box", "b"))
    tiny["nodes"].append(node("b", "box", "a"))
    assert "parent cycle" in problems_of(tiny)


def test_two_roots_are_rejected(tiny):
    tiny["nodes"].append(node("world2", "world", None))
    assert "exactly one root" in problems_of(tiny)


def test_open_polyline_is_rejected(tiny):
    tiny["nodes"][3]["boundingVolume"]["polyline"].pop()
    assert "node 'box_1': boundingVolume: polyline is open" in problems_of(tiny)


def test_self_intersecting_polyline_is_rejected(tiny):
    bow_tie = [[0, 0], [2, 2], [2, 0], [0, 1], [0, 0]]  # non-zero signed area
    tiny["nodes"][3]["boundingVolume"]["polyline"] = bow_tie
    assert "intersects itself" in problems_of(tiny)


def test_zero_area_polyline_is_rejected(tiny):
    tiny["nodes"][3]["boundingVolume"]["polyline"] = [[0, 0], [1, 0], [2, 0], [0, 0]]
    assert "zero area" in problems_of(tiny)


def test_nan_origin_is_rejected(tiny):
    tiny["nodes"][2]["origin"]["xyz"][1] = float("nan")
    assert "node 'rack_a_l0': origin or height has a non-finite value" in problems_of(tiny)


def test_nan_in_json_text_is_rejected(tmp_path, tiny):
    path = tmp_path / "m.json"
    path.write_text(json.dumps(tiny).replace('"xyz": [1.0, 0.0, 0.5]', '"xyz": [NaN, 0.0, 0.5]'))
    with pytest.raises(WorldModelError, match="not valid JSON"):
        WorldModel.load(str(path))


def test_missing_field_and_bad_height_are_schema_errors(tiny):
    del tiny["nodes"][1]["origin"]["rpy"]
    tiny["nodes"][3]["boundingVolume"]["height"] = 0
    text = problems_of(tiny)
    assert "nodes/1/origin: 'rpy' is a required property" in text
    assert "nodes/3/boundingVolume/height" in text


def test_bad_id_characters_are_rejected(tiny):
    tiny["nodes"][3]["id"] = "box-1"
    tiny["nodes"][3]["parent"] = "rack_a_l0"
    assert "nodes/3/id" in problems_of(tiny)


def test_inconsistent_children_list_is_rejected(tiny):
    tiny["nodes"][1]["children"] = ["box_1"]
    assert "children ['box_1'] do not match" in problems_of(tiny)


def test_all_problems_are_reported_at_once(tiny):
    tiny["nodes"][3]["parent"] = "nowhere"
    tiny["nodes"].append(node("rack_a", "rack", "world"))
    text = problems_of(tiny)
    assert "unknown parent" in text and "duplicate id" in text


def test_world_pose_is_product_of_transforms_from_root(tiny):
    # rack yawed 90 deg at (1, 0, 0.5); level at rack (0, 0, 0.2); box at level (0.3, 0, 0)
    tiny["nodes"][1]["origin"]["rpy"] = [0, 0, math.pi / 2]
    tiny["nodes"][2]["origin"]["xyz"] = [0, 0, 0.2]
    tiny["nodes"][3]["origin"]["xyz"] = [0.3, 0, 0]
    model = WorldModel.from_dict(tiny)
    tf = model.world_transform("box_1")
    np.testing.assert_allclose(tf[:3, 3], [1.0, 0.3, 0.7], atol=1e-12)
    expected = (
        rotations.transform_from_xyz_rpy([1.0, 0, 0.5], [0, 0, math.pi / 2])
        @ rotations.transform_from_xyz_rpy([0, 0, 0.2], [0, 0, 0])
        @ rotations.transform_from_xyz_rpy([0.3, 0, 0], [0, 0, 0])
    )
    np.testing.assert_allclose(tf, expected, atol=1e-12)


def test_world_aabb_is_the_extruded_polyline_centred_on_the_origin(tiny):
    model = WorldModel.from_dict(tiny)
    box = model.world_aabb("box_1")
    np.testing.assert_allclose(box.min, [0.6, -0.1, 0.3], atol=1e-12)
    np.testing.assert_allclose(box.max, [0.8, 0.1, 0.5], atol=1e-12)
    assert model.volume("box_1") == pytest.approx(0.008)


def test_world_aabb_of_a_rotated_node_grows_to_cover_it(tiny):
    tiny["nodes"][3]["origin"]["rpy"] = [0, 0, math.pi / 4]
    box = WorldModel.from_dict(tiny).world_aabb("box_1")
    half_diag = 0.1 * math.sqrt(2)
    assert box.size[0] == pytest.approx(2 * half_diag)
    assert box.size[2] == pytest.approx(0.2)


def test_translate_in_world_goes_through_the_parent_rotation(tiny):
    tiny["nodes"][1]["origin"]["rpy"] = [0, 0, math.pi / 2]
    model = WorldModel.from_dict(tiny)
    before = model.world_transform("box_1")[:3, 3]
    model.translate_in_world("box_1", [0.1, 0.0, 0.0])
    np.testing.assert_allclose(
        model.world_transform("box_1")[:3, 3], before + [0.1, 0, 0], atol=1e-12
    )


def test_save_and_reload_round_trip(tmp_path, example_path):
    model = WorldModel.load(example_path)
    path = tmp_path / "again.json"
    path.write_text(dumps(model.to_dict()))
    again = WorldModel.load(str(path))
    assert again.to_dict() == model.to_dict()


def test_schema_file_matches_the_schema_in_code():
    import os

    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "..", "schema", "world_model.schema.json")) as f:
        assert json.load(f) == WORLD_MODEL_SCHEMA
