"""Bridge core: dedup across cycles, document contents, restart, applying confirmed updates."""

import json
import os

import pytest

from wm_json_bridge.bridge import Bridge
from wm_json_bridge.config import BridgeConfig
from wm_json_bridge.detections import EXCEEDING, MISSING, Cycle
from wm_json_bridge.journal import read_journal
from wm_json_bridge.model import WorldModel

from test_attribution import det

GONE_B3 = det(MISSING, (0.0, -0.37, 0.95), (0.2, 0.15, 0.1), region_id="box_b3")
NEW_L0 = det(EXCEEDING, (0.75, -0.3, 0.45), (0.1, 0.1, 0.08))


def make(tmp_path, example_path, **kw):
    kw.setdefault("journal_path", str(tmp_path / "j.jsonl"))
    kw.setdefault("report_min_cycles", 1)  # these tests are about what follows a report
    return Bridge(BridgeConfig(model_path=example_path, **kw))


def cycle(t, dets, **kw):
    return Cycle(float(t), "world", list(dets), mode="regions", source_node="/detector", **kw)


def events(docs):
    return [(d["event"], d["attribution"]["type"]) for d in docs]


def test_document_carries_everything_the_planner_needs(tmp_path, example_path):
    b = make(tmp_path, example_path, robot_id="r7")
    docs, _ = b.process(cycle(12.5, [NEW_L0], exceeding_ratio=0.1, volume_threshold_m3=0.001))
    d = docs[0]
    assert (d["type"], d["event"], d["kind"], d["seq"], d["track_id"]) == (
        "inconsistency",
        "detected",
        "exceeding",
        1,
        1,
    )
    assert d["center"] == [0.75, -0.3, 0.45] and d["volume_m3"] == pytest.approx(0.0064)
    assert d["bounds"]["min"] == pytest.approx([0.65, -0.4, 0.37])
    assert (d["frame_id"], d["stamp"], d["first_seen"], d["last_seen"]) == (
        "world",
        12.5,
        12.5,
        12.5,
    )
    assert d["source"] == {
        "robot": "r7",
        "node": "/detector",
        "mode": "regions",
        "model_id": "",
        "target_id": "",
        "algorithm": "",
    }
    assert d["thresholds"] == {
        "exceeding_ratio": 0.1,
        "missing_ratio": 0.0,
        "volume_threshold_m3": 0.001,
    }
    assert d["world_model"]["version"] == 0
    json.dumps(d, allow_nan=False)


def test_same_inconsistency_in_consecutive_cycles_is_reported_once(tmp_path, example_path):
    b = make(tmp_path, example_path)
    first, _ = b.process(cycle(1, [GONE_B3]))
    jittered = det(MISSING, (0.02, -0.36, 0.95), (0.2, 0.15, 0.1), region_id="box_b3")
    assert b.process(cycle(2, [jittered]))[0] == []
    assert b.process(cycle(3, [GONE_B3]))[0] == []
    cleared, _ = b.process(cycle(4, []))
    assert events(first) == [("detected", "object_missing")]
    assert events(cleared) == [("cleared", "object_missing")]
    c = cleared[0]
    assert (c["track_id"], c["first_seen"], c["last_seen"], c["cycles_seen"]) == (1, 1.0, 3.0, 3)


def test_reappearing_after_it_disappeared_is_reported_again(tmp_path, example_path):
    b = make(tmp_path, example_path)
    b.process(cycle(1, [GONE_B3]))
    b.process(cycle(2, []))
    again, _ = b.process(cycle(3, [GONE_B3]))
    assert events(again) == [("detected", "object_missing")] and again[0]["track_id"] == 3


def test_missed_cycles_allowance(tmp_path, example_path):
    b = make(tmp_path, example_path, dedup_max_missed_cycles=1)
    b.process(cycle(1, [GONE_B3]))
    assert b.process(cycle(2, []))[0] == []  # one miss tolerated
    assert b.process(cycle(3, [GONE_B3]))[0] == []
    b.process(cycle(4, []))
    assert events(b.process(cycle(5, []))[0]) == [("cleared", "object_missing")]


def test_different_region_or_far_centre_is_a_different_inconsistency(tmp_path, example_path):
    b = make(tmp_path, example_path)
    b.process(cycle(1, [NEW_L0]))
    moved = det(EXCEEDING, (0.75 + 0.5, -0.3, 0.45), (0.1, 0.1, 0.08))
    docs, _ = b.process(cycle(2, [moved]))
    assert sorted(d["event"] for d in docs) == ["cleared", "detected"]


def test_bad_detections_are_dropped_with_a_warning(tmp_path, example_path):
    b = make(tmp_path, example_path)
    nan = det(EXCEEDING, (float("nan"), 0, 0))
    docs, warnings = b.process(cycle(1, [nan, NEW_L0]))
    assert len(docs) == 1 and "non-finite" in warnings[0]


def test_restart_keeps_live_inconsistencies_and_the_sequence(tmp_path, example_path):
    b = make(tmp_path, example_path)
    b.process(cycle(1, [GONE_B3, NEW_L0]))
    b.close()
    b2 = make(tmp_path, example_path)
    assert b2.process(cycle(2, [GONE_B3, NEW_L0]))[0] == []  # not re-reported after restart
    docs, _ = b2.process(cycle(3, [NEW_L0]))
    assert events(docs) == [("cleared", "object_missing")] and docs[0]["seq"] == 3


def test_works_without_a_model(tmp_path):
    b = Bridge(BridgeConfig(journal_path=str(tmp_path / "j.jsonl"), report_min_cycles=1))
    docs, _ = b.process(cycle(1, [GONE_B3]))
    assert docs[0]["attribution"]["type"] == "unattributed" and docs[0]["world_model"] is None


def test_confirmed_updates_write_a_new_model_version(tmp_path, example_path):
    b = make(tmp_path, example_path, apply_updates=True, confirm_cycles=2)
    b.process(cycle(1, [GONE_B3, NEW_L0]))
    docs, _ = b.process(cycle(2, [GONE_B3, NEW_L0]))
    assert [d["type"] for d in docs] == ["model_version"]
    v = docs[0]
    assert v["version"] == 1 and os.path.basename(v["path"]) == "world_model_example.v1.json"
    assert {a["action"] for a in v["applied"]} == {"remove", "add"}
    new = WorldModel.load(v["path"])
    assert "box_b3" not in new.nodes and "unknown_2" in new.nodes
    assert new.nodes["unknown_2"].parent == "rack_r1_l0"
    assert new.world_aabb("unknown_2").center == pytest.approx(NEW_L0.center)
    assert b.process(cycle(3, [GONE_B3, NEW_L0]))[0] == []  # applied once only
    assert "box_b3" in WorldModel.load(example_path).nodes  # the original stays


def test_restart_continues_from_the_newest_version(tmp_path, example_path):
    b = make(tmp_path, example_path, apply_updates=True, confirm_cycles=1)
    b.process(cycle(1, [GONE_B3]))
    b.close()
    b2 = make(tmp_path, example_path, apply_updates=True, confirm_cycles=1)
    assert b2.model.version == 1 and "box_b3" not in b2.model.nodes
    assert b2.startup_docs == []
    assert b2.process(cycle(2, [GONE_B3]))[0] == []  # not applied again


def test_a_version_file_without_its_journal_record_gets_one_on_restart(tmp_path, example_path):
    b = make(tmp_path, example_path, apply_updates=True, confirm_cycles=1)
    b.process(cycle(1, [GONE_B3]))
    b.close()
    journal = tmp_path / "j.jsonl"
    lines = journal.read_bytes().split(b"\n")
    journal.write_bytes(b"\n".join(lines[:-2]) + b"\n")  # crash before the version record
    b2 = make(tmp_path, example_path, apply_updates=True, confirm_cycles=1)
    assert [d["type"] for d in b2.startup_docs] == ["model_version"]
    seqs = [r["seq"] for r in read_journal(str(journal)).records]
    assert seqs == [1, 2]


def test_moved_object_is_moved_in_the_next_version(tmp_path, example_path):
    b = make(tmp_path, example_path, apply_updates=True, confirm_cycles=1)
    there = det(EXCEEDING, (0.6, -0.37, 0.95), (0.2, 0.15, 0.1))
    docs, _ = b.process(cycle(1, [GONE_B3, there]))
    assert docs[-1]["applied"][0]["action"] == "move"
    moved = WorldModel.load(docs[-1]["path"]).world_aabb("box_b3").center
    assert moved[0] == pytest.approx(0.6)


def test_regions_mode_merges_one_object_split_across_free_regions(tmp_path, example_path):
    b = make(tmp_path, example_path)
    left = det(EXCEEDING, (0.65, -0.3, 0.45), (0.05, 0.1, 0.08), region_id="rack_r1_l0_free_1")
    right = det(EXCEEDING, (0.79, -0.3, 0.45), (0.05, 0.1, 0.08), region_id="rack_r1_l0_free_3")
    far = det(EXCEEDING, (2.6, -0.3, 1.2), (0.05, 0.05, 0.05))
    docs, _ = b.process(cycle(1, [left, right, far]))
    assert len(docs) == 2
    merged = docs[0]
    assert merged["bounds"]["min"][0] == pytest.approx(0.6)
    assert merged["bounds"]["max"][0] == pytest.approx(0.84)
    assert merged["volume_m3"] == pytest.approx(left.volume_m3 + right.volume_m3)
    assert merged["region"] == {"id": "", "name": "rack_r1_l0_free_1+rack_r1_l0_free_3"}
    assert merged["attribution"]["rack_id"] == "rack_r1"


def test_octree_mode_does_not_merge_exceedings_farther_than_the_gap(tmp_path, example_path):
    b = make(tmp_path, example_path)
    left = det(EXCEEDING, (0.65, -0.3, 0.45), (0.05, 0.1, 0.08))
    right = det(EXCEEDING, (0.83, -0.3, 0.45), (0.05, 0.1, 0.08))  # 0.08 m apart > 0.05
    docs, _ = b.process(Cycle(1.0, "world", [left, right], mode="octree"))
    assert len(docs) == 2


def test_octree_mode_merges_overlapping_exceedings(tmp_path, example_path):
    """A box behind a rack post: the piece right of the post lies inside the main piece's bounds."""
    main = det(EXCEEDING, (0.7, -0.3, 0.45), (0.15, 0.1, 0.08))
    piece = det(EXCEEDING, (0.82, -0.36, 0.45), (0.03, 0.04, 0.08))
    docs, _ = make(tmp_path, example_path).process(Cycle(1.0, "world", [main, piece], mode="octree"))
    assert len(docs) == 1
    assert docs[0]["volume_m3"] == pytest.approx(main.volume_m3 + piece.volume_m3)
    assert docs[0]["bounds"]["max"][0] == pytest.approx(0.85)
    off = make(tmp_path / "off", example_path, merge_exceeding_gap_m=0.0)
    assert len(off.process(Cycle(1.0, "world", [main, piece], mode="octree"))[0]) == 2


def test_octree_mode_merges_pieces_a_voxel_apart(tmp_path, example_path):
    """The fleet rostest's box_new: the main cluster x 2.04-2.36 m and a corner piece x 2.38-2.50 m."""
    main = det(EXCEEDING, (2.2, -0.32, 0.48), (0.16, 0.22, 0.08))
    corner = det(EXCEEDING, (2.44, -0.15, 0.54), (0.06, 0.03, 0.02))
    docs, _ = make(tmp_path, example_path).process(Cycle(1.0, "world", [main, corner], mode="octree"))
    assert len(docs) == 1
    assert docs[0]["bounds"]["max"][0] == pytest.approx(2.5)


def test_pieces_of_one_missing_box_give_one_update(tmp_path, example_path):
    """box_b3 seen past a rack post arrives as two missing clusters (octree mode)."""
    b = make(tmp_path, example_path)
    left = det(MISSING, (-0.19, -0.43, 0.97), (0.1, 0.05, 0.1))
    right = det(MISSING, (0.17, -0.42, 0.97), (0.1, 0.05, 0.1))
    docs, _ = b.process(Cycle(1.0, "world", [left, right], mode="octree"))
    assert [d["attribution"]["object_id"] for d in docs] == ["box_b3"]
    assert docs[0]["volume_m3"] == pytest.approx(left.volume_m3 + right.volume_m3)
    assert docs[0]["bounds"]["min"][0] == pytest.approx(-0.29)
    assert docs[0]["bounds"]["max"][0] == pytest.approx(0.27)


def test_missing_pieces_of_different_objects_stay_apart(tmp_path, example_path):
    b = make(tmp_path, example_path)
    docs, _ = b.process(cycle(1, [GONE_B3, det(MISSING, (-0.6, -0.32, 0.5), (0.2, 0.1, 0.1))]))
    assert sorted(d["attribution"]["object_id"] for d in docs) == ["box_b1", "box_b3"]


def test_missing_cluster_over_two_boxes_taken_away_together_reports_each_missing(tmp_path, example_path):
    # box_b4 (x -0.9..-0.3) and box_b3 (x -0.2..0.2) on rack_r1 level 1, gone in one cluster.
    both = det(MISSING, (-0.35, -0.33, 0.955), (0.55, 0.2, 0.105))
    b = make(tmp_path, example_path)
    docs, _ = b.process(Cycle(1.0, "world", [both], mode="octree"))
    named = sorted(d["attribution"].get("object_id") for d in docs)
    assert named == ["box_b3", "box_b4"]
    assert all(d["attribution"]["type"] == "object_missing" for d in docs)
    assert sum(d["volume_m3"] for d in docs) == pytest.approx(both.volume_m3)
    # Each piece lies inside its own box.
    for d in docs:
        box = b.model.world_aabb(d["attribution"]["object_id"])
        assert box.contains(d["center"], 0.05)


def test_exceeding_cluster_over_several_free_regions_stays_one_record(tmp_path, example_path):
    wide = det(EXCEEDING, (0.0, -0.3, 0.45), (0.8, 0.1, 0.08))   # across rack_r1 level 0
    b = make(tmp_path, example_path)
    docs, _ = b.process(Cycle(1.0, "world", [wide], mode="octree"))
    assert len(docs) == 1 and docs[0]["attribution"]["type"] == "unknown_object"
