"""Fleet merge rules (fleet.py): several robots' cycles, one journal."""

import pytest

from wm_json_bridge.bridge import Bridge
from wm_json_bridge.config import BridgeConfig
from wm_json_bridge.detections import Cycle
from wm_json_bridge.journal import read_journal

from test_attribution import det
from test_bridge import GONE_B3, NEW_L0


def make(tmp_path, example_path, **kw):
    kw.setdefault("journal_path", str(tmp_path / "j.jsonl"))
    kw.setdefault("report_min_cycles", 1)
    kw.setdefault("robots", ["robot_1", "robot_2", "robot_3"])
    return Bridge(BridgeConfig(model_path=example_path, **kw))


def cyc(robot, t, dets):
    return Cycle(float(t), "world", list(dets), mode="regions", robot_id=robot)


def run(b, robot, t, dets):
    docs, warnings = b.process(cyc(robot, t, dets))
    assert warnings == []
    return [(d["event"], d["track_id"], d["sources"], d["source"]["robot"]) for d in docs]


def test_same_change_seen_by_two_robots_is_one_update_naming_both(tmp_path, example_path):
    b = make(tmp_path, example_path)
    assert run(b, "robot_1", 1, [GONE_B3]) == [("detected", 1, ["robot_1"], "robot_1")]
    assert run(b, "robot_2", 1.2, [GONE_B3]) == [("seen", 1, ["robot_1", "robot_2"], "robot_2")]
    # Both keep reporting it: nothing more.
    assert run(b, "robot_1", 2, [GONE_B3]) == []
    assert run(b, "robot_2", 2.2, [GONE_B3]) == []
    recs = read_journal(b.journal.path).records
    assert [r["event"] for r in recs if r["track_id"] == 1] == ["detected", "seen"]
    assert recs[-1]["text"].startswith("seen by robot_2 too: object box_b3 missing")


def test_two_robots_seeing_different_parts_of_one_missing_box_name_one_change(
    tmp_path, example_path
):
    left = det("missing", (-0.12, -0.37, 0.95), (0.08, 0.15, 0.1), region_id="box_b3")
    right = det("missing", (0.12, -0.37, 0.95), (0.08, 0.15, 0.1), region_id="box_b3")
    b = make(tmp_path, example_path)
    assert run(b, "robot_1", 1, [left]) == [("detected", 1, ["robot_1"], "robot_1")]
    # The centres are 0.24 m apart (> dedup_distance_m), but both are box_b3 missing.
    assert run(b, "robot_2", 1.5, [right]) == [("seen", 1, ["robot_1", "robot_2"], "robot_2")]


def test_change_contradicted_by_a_later_look_of_another_robot_is_resolved(tmp_path, example_path):
    b = make(tmp_path, example_path)
    run(b, "robot_1", 1, [GONE_B3])
    run(b, "robot_2", 2, [GONE_B3])
    # robot_2 looks again: the box is back (its map agrees with the model there) ...
    assert run(b, "robot_2", 3, []) == [("resolved", 1, ["robot_1", "robot_2"], "robot_2")]
    doc = read_journal(b.journal.path).records[-1]
    assert (doc["resolved_by"], doc["holders"], doc["last_seen"]) == ("robot_2", ["robot_1"], 2.0)
    assert doc["text"] == "resolved by robot_2: object box_b3 missing (box on rack rack_r1 level 1)"
    # ... while robot_1's older map still says missing: no new update from that stale look.
    assert run(b, "robot_1", 4, [GONE_B3]) == []
    assert run(b, "robot_1", 5, [GONE_B3]) == []
    # robot_1 saw it back too, later, and then it goes missing again: a new update.
    assert run(b, "robot_1", 6, []) == []
    assert run(b, "robot_1", 7, [GONE_B3]) == [("detected", 4, ["robot_1"], "robot_1")]


def test_the_last_holder_letting_go_clears_it(tmp_path, example_path):
    b = make(tmp_path, example_path)
    run(b, "robot_1", 1, [GONE_B3])
    assert run(b, "robot_1", 2, []) == [("cleared", 1, ["robot_1"], "robot_1")]


def test_a_robot_that_never_looked_there_does_not_resolve(tmp_path, example_path):
    b = make(tmp_path, example_path)
    run(b, "robot_1", 1, [GONE_B3])
    # robot_1 drove on; robot_2 and robot_3 work elsewhere and report other things or nothing.
    assert run(b, "robot_2", 2, []) == []
    assert run(b, "robot_3", 2.5, [NEW_L0]) == [("detected", 2, ["robot_3"], "robot_3")]
    assert run(b, "robot_2", 3, []) == []
    assert set(b.tracker.tracks) == {1, 2}
    # robot_1's nodes die: it sends no more cycles, and nothing it holds is lost.
    for t in range(4, 10):
        run(b, "robot_2", t, [])
    assert b.tracker.tracks[1].holders == {"robot_1"}


def test_sources_holders_and_tombstones_survive_a_restart(tmp_path, example_path):
    b = make(tmp_path, example_path)
    run(b, "robot_1", 1, [GONE_B3])
    run(b, "robot_2", 2, [GONE_B3])
    run(b, "robot_3", 2.5, [NEW_L0])
    run(b, "robot_3", 3, [])  # robot_3's change cleared
    run(b, "robot_1", 3.5, [GONE_B3, NEW_L0])  # robot_1: the same place anew, a new track (4)
    run(b, "robot_3", 4, [NEW_L0])  # robot_3 sees it again: joins track 4
    run(b, "robot_3", 4.5, [])  # ... and back: resolved, robot_1 keeps a tombstone
    b.close()
    seqs = [r["seq"] for r in read_journal(str(tmp_path / "j.jsonl")).records]
    b = make(tmp_path, example_path)
    assert set(b.tracker.tracks) == {1}
    assert (b.tracker.tracks[1].sources, b.tracker.tracks[1].holders) == (
        ["robot_1", "robot_2"],
        {"robot_1", "robot_2"},
    )
    # No repeat after the restart: both holders continue, robot_1's stale look stays silent.
    assert run(b, "robot_1", 5, [GONE_B3, NEW_L0]) == []
    assert run(b, "robot_2", 5, [GONE_B3]) == []
    # The sequence continues without a gap.
    assert run(b, "robot_2", 6, []) == [("resolved", 1, ["robot_1", "robot_2"], "robot_2")]
    assert read_journal(b.journal.path).records[-1]["seq"] == seqs[-1] + 1


def test_each_robot_confirms_on_its_own_cycles(tmp_path, example_path):
    b = make(tmp_path, example_path, report_min_cycles=2, report_ungrown_min_cycles=0)  # one repeated cluster
    # Two robots seeing it once each is no confirmation: a flicker in each map.
    assert run(b, "robot_1", 1, [GONE_B3]) == []
    assert run(b, "robot_2", 1.1, [GONE_B3]) == []
    assert run(b, "robot_1", 2, [GONE_B3]) == [("detected", 1, ["robot_1"], "robot_1")]
    assert run(b, "robot_2", 2.1, [GONE_B3]) == [("seen", 1, ["robot_1", "robot_2"], "robot_2")]


def test_one_robot_without_a_robot_id_in_the_cycle_is_robot_id(tmp_path, example_path):
    b = make(tmp_path, example_path, robots=[], robot_id="r7")
    docs, _ = b.process(Cycle(1.0, "world", [GONE_B3], mode="regions"))
    assert (docs[0]["source"]["robot"], docs[0]["sources"]) == ("r7", ["r7"])


@pytest.mark.parametrize(
    "kw, message",
    [
        ({"robots": ["robot_1", "robot/2"]}, "not a robot id"),
        ({"robots": ["robot_1", "robot_1"]}, "twice"),
        ({"robots": ["robot_1"], "robot_topic": "/detector/inconsistencies"}, "{robot}"),
    ],
)
def test_bad_fleet_config_is_refused(kw, message):
    with pytest.raises(ValueError, match=message):
        BridgeConfig(**kw).validate()
