"""Confirmation before the first report (report_min_cycles, report_min_age_s,
report_ungrown_min_cycles): no flicker updates, no updates for a person walking by."""

import dataclasses

from wm_json_bridge.bridge import Bridge
from wm_json_bridge.config import BridgeConfig

from test_attribution import det
from test_bridge import GONE_B3, NEW_L0, cycle, events


def make(tmp_path, example_path, **kw):
    # The older tests repeat one unchanging detection; the growth rule is tested below.
    kw.setdefault("report_ungrown_min_cycles", 0)
    return Bridge(BridgeConfig(model_path=example_path, journal_path=str(tmp_path / "j.jsonl"), **kw))


def run(bridge, per_cycle, period_s=0.1):
    """Docs of each cycle; per_cycle is a list of detection lists."""
    return [bridge.process(cycle(1.0 + k * period_s, dets))[0] for k, dets in enumerate(per_cycle)]


def test_defaults_confirm_over_three_cycles():
    assert (BridgeConfig().report_min_cycles, BridgeConfig().report_min_age_s) == (3, 0.0)


def test_a_one_cycle_flicker_is_never_reported(tmp_path, example_path):
    b = make(tmp_path, example_path)
    docs = run(b, [[NEW_L0], [], [GONE_B3], [GONE_B3], [], []])
    assert all(d == [] for d in docs)
    assert b.journal.next_seq == 1  # nothing journaled either


def test_reported_once_at_the_third_consecutive_cycle_then_cleared_once(tmp_path, example_path):
    b = make(tmp_path, example_path)
    docs = run(b, [[NEW_L0]] * 5 + [[]])
    assert [len(d) for d in docs] == [0, 0, 1, 0, 0, 1]
    assert events(docs[2]) == [("detected", "unknown_object")]
    assert docs[2][0]["text"].startswith("unknown object at (0.75, -0.30, 0.45) m")
    assert events(docs[5]) == [("cleared", "unknown_object")]


def test_a_gap_restarts_the_count(tmp_path, example_path):
    b = make(tmp_path, example_path)
    docs = run(b, [[NEW_L0], [NEW_L0], [], [NEW_L0], [NEW_L0], [NEW_L0]])
    assert [len(d) for d in docs] == [0, 0, 0, 0, 0, 1]


def test_min_age_holds_the_report_until_the_change_lasted(tmp_path, example_path):
    b = make(tmp_path, example_path, report_min_cycles=2, report_min_age_s=0.45)
    docs = run(b, [[GONE_B3]] * 7)
    assert [len(d) for d in docs] == [0, 0, 0, 0, 0, 1, 0]  # first at t 1.0, reported at 1.5


def test_a_confirmed_change_survives_a_restart_without_clear_or_repeat(tmp_path, example_path):
    b = make(tmp_path, example_path)
    assert sum(len(d) for d in run(b, [[GONE_B3]] * 3)) == 1
    b.close()
    b2 = make(tmp_path, example_path)
    docs = run(b2, [[GONE_B3]] * 2 + [[]])
    assert [events(d) for d in docs] == [[], [], [("cleared", "object_missing")]]


def test_one_cycle_config_reports_at_once(tmp_path, example_path):
    b = make(tmp_path, example_path, report_min_cycles=1)
    assert [len(d) for d in run(b, [[NEW_L0]])] == [1]


def grown(detection, factor):
    return dataclasses.replace(detection, volume_m3=detection.volume_m3 * factor)


def test_default_holds_an_unchanging_cluster_for_ten_cycles():
    assert BridgeConfig().report_ungrown_min_cycles == 10


def test_a_cluster_that_never_grows_waits_for_the_ungrown_count(tmp_path, example_path):
    # A person glimpsed at the edge of the view: the same cells for four cycles, then carved free.
    b = make(tmp_path, example_path, report_ungrown_min_cycles=6)
    assert sum(len(d) for d in run(b, [[NEW_L0]] * 4 + [[]] * 2)) == 0
    b2 = make(tmp_path / "b2", example_path, report_ungrown_min_cycles=6)
    assert [len(d) for d in run(b2, [[NEW_L0]] * 7)] == [0, 0, 0, 0, 0, 1, 0]


def test_a_cluster_that_stalled_then_grew_is_reported_at_report_min_cycles(tmp_path, example_path):
    b = make(tmp_path, example_path, report_ungrown_min_cycles=10)
    docs = run(b, [[NEW_L0], [NEW_L0], [grown(NEW_L0, 1.5)], [grown(NEW_L0, 1.5)]])
    assert [len(d) for d in docs] == [0, 0, 1, 0]


def test_a_cluster_growing_at_every_cycle_is_reported_at_its_second(tmp_path, example_path):
    # A box coming into view: each frame adds cells to its cluster.
    b = make(tmp_path, example_path, report_ungrown_min_cycles=10)
    docs = run(b, [[NEW_L0], [grown(NEW_L0, 1.5)], [grown(NEW_L0, 2.0)]])
    assert [len(d) for d in docs] == [0, 1, 0]


def test_growing_count_off_waits_for_report_min_cycles(tmp_path, example_path):
    b = make(tmp_path, example_path, report_ungrown_min_cycles=10, report_growing_min_cycles=0)
    docs = run(b, [[NEW_L0], [grown(NEW_L0, 1.5)], [grown(NEW_L0, 2.0)]])
    assert [len(d) for d in docs] == [0, 0, 1]


def test_a_growing_cluster_past_the_volume_ratio_stays_one_candidate(tmp_path, example_path):
    # Live cycles skip maps: between two of them a box's cluster can gain 5x its cells; its bounds
    # still hold the earlier ones.
    first = det(NEW_L0.kind, (0.7, -0.25, 0.5), (0.03, 0.07, 0.02))
    later = det(NEW_L0.kind, (0.75, -0.3, 0.45), (0.1, 0.12, 0.08))
    assert later.volume_m3 / first.volume_m3 > BridgeConfig().dedup_volume_ratio_max
    docs = run(make(tmp_path, example_path, report_ungrown_min_cycles=10), [[first], [later]])
    assert [len(d) for d in docs] == [0, 1]
    elsewhere = det(NEW_L0.kind, (0.8, -0.3, 0.45), (0.1, 0.12, 0.08))  # does not hold `first`
    docs = run(make(tmp_path / "b2", example_path, report_ungrown_min_cycles=10), [[first], [elsewhere]])
    assert [len(d) for d in docs] == [0, 0]


def test_a_shrinking_cluster_does_not_count_as_grown(tmp_path, example_path):
    b = make(tmp_path, example_path, report_ungrown_min_cycles=5)
    docs = run(b, [[NEW_L0]] + [[grown(NEW_L0, 0.9)]] + [[grown(NEW_L0, 0.8)]] * 3)
    assert [len(d) for d in docs] == [0, 0, 0, 0, 1]


def test_growth_is_per_candidate(tmp_path, example_path):
    far = det(NEW_L0.kind, (0.75, 0.6, 0.45), (0.1, 0.1, 0.08))
    b = make(tmp_path, example_path, report_ungrown_min_cycles=10)
    docs = run(b, [[NEW_L0, far], [grown(NEW_L0, 1.5), far], [grown(NEW_L0, 1.5), far]])
    assert [len(d) for d in docs] == [0, 1, 0]
    assert docs[1][0]["center"] == list(NEW_L0.center)


def test_one_cycle_config_ignores_the_growth_rule(tmp_path, example_path):
    b = make(tmp_path, example_path, report_min_cycles=1, report_ungrown_min_cycles=10)
    assert [len(d) for d in run(b, [[NEW_L0]])] == [1]


def test_a_growing_count_of_one_is_rejected():
    import pytest

    with pytest.raises(ValueError, match="report_growing_min_cycles"):
        BridgeConfig(report_growing_min_cycles=1).validate()


def test_negative_ungrown_count_is_rejected():
    import pytest

    with pytest.raises(ValueError, match="report_ungrown_min_cycles"):
        BridgeConfig(report_ungrown_min_cycles=-1).validate()
