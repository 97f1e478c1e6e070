"""Pair ground truth from truth YAMLs, and the reproduction layouts against Table 7."""
import os

import pytest

from scd_eval import table7
from scd_eval.geometry import Box
from scd_eval.truth import TruthError, boxes_from_truth, pair_truth

SCENARIOS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                         "scenarios", "repro")


def obj(oid, lo, hi, otype="small_box"):
    return {"id": oid, "type": otype, "aabb": {"min": list(lo), "max": list(hi)}}


def test_added_removed_moved_and_unmoving_objects():
    model = boxes_from_truth({"objects": [
        obj("rack", (0, 0, 0), (2, 1, 2), "rack"), obj("a", (0, 0, 0), (1, 1, 1)),
        obj("b", (2, 0, 0), (3, 1, 1)), obj("m", (4, 0, 0), (5, 1, 1))]})
    target = boxes_from_truth({"objects": [
        obj("rack", (0, 0, 0), (2, 1, 2), "rack"), obj("a", (0, 0, 0.005), (1, 1, 1.005)),
        obj("c", (6, 0, 0), (7, 1, 1)), obj("m", (4.5, 0, 0), (5.5, 1, 1))]})
    t = pair_truth(model, target)
    assert [b.id for b in t.unmoving] == ["a"]          # 5 mm is the same place
    assert [b.id for b in t.missing] == ["b", "m"]
    assert [b.id for b in t.exceeding] == ["c", "m"]    # moved = missing + exceeding
    assert t.counts() == (2, 2, 1)
    assert t.missing[1].min == (4.0, 0.0, 0.0) and t.exceeding[1].max == (5.5, 1.0, 1.0)


def test_an_object_moved_by_less_than_its_size_changes_only_outside_its_overlap():
    model = boxes_from_truth({"objects": [obj("m", (4, 0, 0), (5, 1, 1)),
                                          obj("d", (0, 0, 0), (1, 1, 1))]})
    target = boxes_from_truth({"objects": [obj("m", (4.3, 0, 0), (5.3, 1, 1)),
                                           obj("d", (0.5, 0.5, 0), (1.5, 1.5, 1))]})
    t = pair_truth(model, target)
    missing, exceeding = ({b.id: b for b in t.changes(k)} for k in ("missing", "exceeding"))
    assert (missing["m"].min, missing["m"].max) == ((4.0, 0.0, 0.0), (4.3, 1.0, 1.0))
    assert (exceeding["m"].min, exceeding["m"].max) == ((5.0, 0.0, 0.0), (5.3, 1.0, 1.0))
    # moved diagonally: what changed is an L, not a box, so the whole places stay the truth
    assert (missing["d"].min, missing["d"].max) == ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
    assert (exceeding["d"].min, exceeding["d"].max) == ((0.5, 0.5, 0.0), (1.5, 1.5, 1.0))


def test_fixtures_are_never_changes():
    boxes = boxes_from_truth({"objects": [obj("r", (0, 0, 0), (1, 1, 1), "rack")]})
    assert boxes == {}


def test_bad_truth_documents_raise_truth_error():
    with pytest.raises(TruthError, match="objects"):
        boxes_from_truth({"frame_id": "world"})
    with pytest.raises(TruthError, match="#0"):
        boxes_from_truth({"objects": [{"id": "a", "type": "box"}]})
    with pytest.raises(TruthError, match="duplicate"):
        boxes_from_truth({"objects": [obj("a", (0, 0, 0), (1, 1, 1))] * 2})


def test_table7_has_twenty_ordered_pairs():
    assert sorted(table7.TABLE_7) == sorted(table7.ordered_pairs())
    assert len(table7.ordered_pairs()) == 20


def test_reproduction_layouts_match_table7_except_its_two_inconsistent_pairs():
    from scenario_sim import scene   # the simulator's own parser: no skip if it is missing
    boxes = {n: boxes_from_truth({"objects": scene.load_scene(
        os.path.join(SCENARIOS, f"scenario_{n}.yaml")).ground_truth()}) for n in table7.SCENARIOS}
    counts = {p: pair_truth(boxes[p[0]], boxes[p[1]]).counts() for p in table7.ordered_pairs()}
    # 1->4 is printed as 4->1 (an empty rack cannot gain 3 boxes and lose none from 1's three);
    # 2->5 says 2 exceeding, but 5->1 / 5->2 / 5->3 / 5->4 all need scenario 5 to hold 3 boxes.
    assert table7.mismatches(counts) == [((1, 4), (3, 0, 0), (0, 3, 0)),
                                         ((2, 5), (2, 4, 0), (3, 4, 0))]
    assert all(isinstance(b, Box) for b in boxes[1].values())
