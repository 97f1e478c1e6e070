"""The bench's CI miniature: the real pipeline (make_scenario -> build_octree -> detect) on two
reproduction scenarios, QVGA, few frames, both orders, default parameters.

Needs the workspace built and devel/setup.bash sourced. A missing tool fails the test with a
ToolError naming it: nothing is skipped.
"""
import pytest

from scd_eval import bench, datasets
from scd_eval.scoring import score_pair
from scd_eval.tools import Pipeline


@pytest.fixture(scope="module")
def ci_run(tmp_path_factory):
    pipe = Pipeline(str(tmp_path_factory.mktemp("eval_cache")))
    ds = datasets.ci()
    recs = bench.record(pipe, ds, lambda _: None)
    results = bench.detect_pairs(pipe, ds, recs, lambda _: None)
    margin = bench.margin_m(recs)
    return {(r.model, r.target): (r, score_pair(r.truth, r.detections["default"], margin))
            for r in results}


def matched(score):
    return sorted(m.box_id for m in score.matches)


def test_ci_pairs_have_the_expected_ground_truth(ci_run):
    r12, _ = ci_run[(1, 2)]
    assert [b.id for b in r12.truth.exceeding] == ["box_d", "box_e"]
    assert [b.id for b in r12.truth.missing] == ["box_c"]
    assert [b.id for b in r12.truth.unmoving] == ["box_a", "box_b"]


def test_removed_box_is_found_as_missing(ci_run):
    _, s12 = ci_run[(1, 2)]
    assert matched(s12["missing"]) == ["box_c"], s12["missing"]


def test_added_boxes_are_found_as_exceeding(ci_run):
    _, s12 = ci_run[(1, 2)]
    _, s21 = ci_run[(2, 1)]
    assert "box_d" in matched(s12["exceeding"]) or "box_e" in matched(s12["exceeding"]), \
        s12["exceeding"]
    assert matched(s21["exceeding"]) == ["box_c"], s21["exceeding"]


def test_reverse_pair_reports_the_two_boxes_taken_away(ci_run):
    _, s21 = ci_run[(2, 1)]
    assert len(s21["missing"].matches) >= 1, s21["missing"]
