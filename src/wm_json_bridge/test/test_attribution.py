"""Attribution of inconsistencies to World Model objects: missing, unknown, moved."""

import pytest

from wm_json_bridge.attribution import Attributor
from wm_json_bridge.bridge import Bridge
from wm_json_bridge.config import BridgeConfig
from wm_json_bridge.detections import EXCEEDING, MISSING, Cycle, Detection
from wm_json_bridge.model import WorldModel


def det(kind, center, half=(0.1, 0.1, 0.1), region_id="", volume=None):
    lo = tuple(c - h for c, h in zip(center, half))
    hi = tuple(c + h for c, h in zip(center, half))
    vol = volume if volume is not None else 8 * half[0] * half[1] * half[2]
    return Detection(kind, tuple(center), vol, lo, hi, 10, region_id, "")


@pytest.fixture
def example(example_path):
    return WorldModel.load(example_path)


@pytest.fixture
def attributor(example):
    return Attributor(example, BridgeConfig())


def test_missing_over_a_modelled_box_names_it(attributor):
    # box_b3 (ANC20) on rack_r1 level 1: world x -0.2..0.2, y -0.52..-0.22, z 0.85..1.05
    att = attributor.attribute(det(MISSING, (0.0, -0.37, 0.95), (0.18, 0.13, 0.09)), "world")
    assert att["type"] == "object_missing"
    assert att["object_id"] == "box_b3"
    assert (att["rack_id"], att["level"], att["container_id"]) == ("rack_r1", 1, "rack_r1_l1")
    assert att["text"] == "object box_b3 missing (box on rack rack_r1 level 1)"


def test_missing_named_by_region_id_uses_the_object_directly(attributor):
    att = attributor.attribute(det(MISSING, (5, 5, 5), region_id="pallet_p2"), "world")
    assert att["object_id"] == "pallet_p2"
    assert att["where"] == "in floor_area floor_f1"


def test_missing_in_empty_space_is_unattributed(attributor):
    att = attributor.attribute(det(MISSING, (0.75, 0.2, 0.6)), "world")
    assert att["type"] == "unattributed"
    # The text alone tells the operator what and where (kind, place), not only why it is unnamed.
    assert att["text"].startswith("missing space at (0.75, 0.20, 0.60) m")
    assert att["text"].endswith(": no modelled object covers 30 % of it")


def test_unattributed_missing_on_a_rack_level_names_it(attributor):
    att = attributor.attribute(det(MISSING, (0.75, -0.3, 0.45), (0.03, 0.03, 0.03)), "world")
    assert att["type"] == "unattributed"
    assert (att["rack_id"], att["level"]) == ("rack_r1", 0)
    assert att["text"].startswith("missing space at (0.75, -0.30, 0.45) m on rack rack_r1 level 0: ")


def test_without_a_model_the_text_still_names_kind_and_place():
    att = Attributor(None, BridgeConfig()).attribute(det(EXCEEDING, (1.0, 2.0, 0.5)), "world")
    assert att["text"] == "exceeding space at (1.00, 2.00, 0.50) m: no World Model loaded"


def test_exceeding_in_free_space_is_an_unknown_object_on_the_rack_level(attributor):
    att = attributor.attribute(det(EXCEEDING, (0.75, -0.3, 0.45)), "world")
    assert att["type"] == "unknown_object"
    assert (att["rack_id"], att["level"]) == ("rack_r1", 0)
    assert att["text"] == "unknown object at (0.75, -0.30, 0.45) m on rack rack_r1 level 0"


def test_exceeding_on_the_floor_area(attributor):
    att = attributor.attribute(det(EXCEEDING, (0.35, -3.0, 0.3)), "world")
    assert att["container_id"] == "floor_f1"
    assert "in floor_area floor_f1" in att["text"]


def test_exceeding_outside_every_container_still_gets_its_position(attributor):
    att = attributor.attribute(det(EXCEEDING, (10.0, 10.0, 0.5)), "world")
    assert att == {"type": "unknown_object", "text": "unknown object at (10.00, 10.00, 0.50) m"}


def test_other_frame_is_not_attributed(attributor):
    att = attributor.attribute(det(MISSING, (0.0, -0.37, 0.95)), "odom")
    assert att["type"] == "unattributed" and "odom" in att["reason"]


def bridge(tmp_path, example_path, **kw):
    kw.setdefault("report_min_cycles", 1)
    cfg = BridgeConfig(model_path=example_path, journal_path=str(tmp_path / "j.jsonl"), **kw)
    return Bridge(cfg)


def test_missing_and_exceeding_of_similar_size_nearby_are_one_moved_object(tmp_path, example_path):
    b = bridge(tmp_path, example_path)
    gone = det(MISSING, (0.0, -0.37, 0.95), (0.2, 0.15, 0.1), region_id="box_b3")
    there = det(EXCEEDING, (0.6, -0.37, 0.95), (0.18, 0.14, 0.1), volume=0.003)
    docs, _ = b.process(Cycle(1.0, "world", [gone, there]))
    m, e = docs
    assert m["attribution"]["type"] == e["attribution"]["type"] == "object_moved"
    assert m["attribution"]["object_id"] == e["attribution"]["object_id"] == "box_b3"
    assert e["attribution"]["displacement"] == pytest.approx([0.6, 0.0, 0.0])
    assert m["attribution"]["paired_seq"] == e["seq"] and e["attribution"]["paired_seq"] == m["seq"]
    assert e["text"] == "object box_b3 moved by (0.60, 0.00, 0.00) m"


def test_pairs_too_far_apart_or_too_different_stay_separate(tmp_path, example_path):
    b = bridge(tmp_path, example_path, moved_max_distance_m=0.5)
    gone = det(MISSING, (0.0, -0.37, 0.95), (0.2, 0.15, 0.1), region_id="box_b3")
    far = det(EXCEEDING, (0.7, -0.37, 0.95), (0.2, 0.15, 0.1))
    tiny = det(EXCEEDING, (0.3, -0.37, 0.95), (0.03, 0.03, 0.03))
    docs, _ = b.process(Cycle(1.0, "world", [gone, far, tiny]))
    assert [d["attribution"]["type"] for d in docs] == [
        "object_missing",
        "unknown_object",
        "unknown_object",
    ]


def test_an_exceeding_appearing_later_pairs_with_a_live_missing(tmp_path, example_path):
    b = bridge(tmp_path, example_path)
    gone = det(MISSING, (0.0, -0.37, 0.95), (0.2, 0.15, 0.1), region_id="box_b3")
    there = det(EXCEEDING, (0.5, -0.37, 0.95), (0.2, 0.15, 0.1))
    first, _ = b.process(Cycle(1.0, "world", [gone]))
    second, _ = b.process(Cycle(2.0, "world", [gone, there]))
    assert len(second) == 1
    att = second[0]["attribution"]
    assert att["type"] == "object_moved" and att["paired_seq"] == first[0]["seq"]
    assert att["role"] == "exceeding"
