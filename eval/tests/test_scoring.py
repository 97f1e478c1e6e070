"""The matching rule and TP/FP/TN/FN/TPR/FPR on hand-made results whose outcome is known."""
import pytest

from scd_eval.geometry import Box, Detection
from scd_eval.scoring import ClassScore, score_class, score_pair, total
from scd_eval.truth import PairTruth

VOXEL = 0.05


def box(oid, x):
    """A 0.4 x 0.3 x 0.2 m box with its min corner at (x, 0, 0)."""
    return Box(oid, (x, 0.0, 0.0), (x + 0.4, 0.3, 0.2))


def det(kind, center, half=0.1):
    lo = tuple(c - half for c in center)
    hi = tuple(c + half for c in center)
    return Detection(kind, tuple(center), lo, hi, 0.001, 8)


def test_cluster_centre_inside_the_box_is_a_true_positive():
    s = score_class([box("a", 0.0)], [], [det("exceeding", (0.2, 0.15, 0.1))], VOXEL)
    assert (s.tp, s.fp, s.tn, s.fn) == (1, 0, 0, 0)
    assert s.matches[0].box_id == "a"
    assert s.matches[0].center_error_m == pytest.approx(0.0)


def test_centre_within_one_voxel_outside_the_box_still_matches():
    s = score_class([box("a", 0.0)], [], [det("exceeding", (0.44, 0.15, 0.1))], VOXEL)
    assert s.tp == 1


def test_centre_beyond_one_voxel_is_a_false_positive_and_the_change_a_false_negative():
    s = score_class([box("a", 0.0)], [], [det("exceeding", (0.46, 0.15, 0.1), half=0.01)], VOXEL)
    assert (s.tp, s.fp, s.fn) == (0, 1, 1)


def test_each_object_is_matched_at_most_once():
    clusters = [det("missing", (0.1, 0.1, 0.1)), det("missing", (0.3, 0.1, 0.1))]
    s = score_class([box("a", 0.0)], [], clusters, VOXEL)
    assert (s.tp, s.fp, s.fn) == (1, 1, 0)


def test_matching_is_maximal_whatever_the_cluster_order():
    # Cluster 0 fits both boxes (their grown boxes overlap), cluster 1 only the first: a greedy
    # match of cluster 0 to box "a" would leave cluster 1 unmatched.
    a, b = box("a", 0.0), box("b", 0.45)
    clusters = [det("exceeding", (0.42, 0.15, 0.1)), det("exceeding", (0.1, 0.15, 0.1))]
    s = score_class([a, b], [], clusters, VOXEL)
    assert (s.tp, s.fp, s.fn) == (2, 0, 0)
    assert sorted(m.box_id for m in s.matches) == ["a", "b"]


def test_unmoving_object_is_a_true_negative_unless_a_cluster_overlaps_it():
    unmoving = [box("u1", 1.0), box("u2", 2.0)]
    s = score_class([], unmoving, [det("exceeding", (2.2, 0.15, 0.1))], VOXEL)
    assert (s.tp, s.fp, s.tn, s.fn) == (0, 1, 1, 0)
    assert s.fpr == pytest.approx(0.5)
    assert s.tpr is None


def test_touching_bounds_are_not_an_overlap():
    unmoving = [box("u", 1.0)]
    touching = Detection("exceeding", (0.9, 0.15, 0.1), (0.8, 0.0, 0.0), (1.0, 0.3, 0.2))
    assert score_class([], unmoving, [touching], VOXEL).tn == 1


def test_known_pair_outcome_and_rates_per_class():
    # Model -> target: a and b added (exceeding), c removed (missing), u unmoving.
    truth = PairTruth(exceeding=[box("a", 0.0), box("b", 1.0)], missing=[box("c", 2.0)],
                      unmoving=[box("u", 3.0)])
    detections = [
        det("exceeding", (0.2, 0.15, 0.1)),    # TP for a
        det("exceeding", (3.2, 0.15, 0.1)),    # FP, on the unmoving box: u is no TN
        det("exceeding", (5.0, 5.0, 5.0)),     # FP in empty space
        det("missing", (2.2, 0.15, 0.1)),      # TP for c
        det("missing", (0.2, 0.15, 0.1)),      # FP: a was added, not removed
    ]
    scores = score_pair(truth, detections, VOXEL)
    e, m = scores["exceeding"], scores["missing"]
    assert (e.tp, e.fp, e.tn, e.fn) == (1, 2, 0, 1)
    assert (m.tp, m.fp, m.tn, m.fn) == (1, 1, 1, 0)
    assert e.tpr == pytest.approx(0.5) and e.fpr == pytest.approx(1.0)
    assert m.tpr == pytest.approx(1.0) and m.fpr == pytest.approx(0.5)


def test_totals_sum_counts_before_computing_rates():
    s = total([ClassScore(tp=1, fn=1, tn=3), ClassScore(tp=2, fp=1)])
    assert (s.tp, s.fp, s.tn, s.fn) == (3, 1, 3, 1)
    assert s.tpr == pytest.approx(0.75) and s.fpr == pytest.approx(0.25)
    assert total([]).as_dict()["tpr"] is None


def test_centre_errors_are_reported_as_medians():
    s = score_class([box("a", 0.0), box("b", 1.0)], [],
                    [det("missing", (0.2, 0.15, 0.1)), det("missing", (1.23, 0.19, 0.1))], VOXEL)
    d = s.as_dict()
    assert d["center_error_median_m"] == pytest.approx(0.025)


def test_bad_inputs_raise_clear_errors():
    with pytest.raises(ValueError, match="margin_m"):
        score_class([], [], [], -1.0)
    with pytest.raises(ValueError, match="kind"):
        Detection("moved", (0, 0, 0), (0, 0, 0), (1, 1, 1))
    with pytest.raises(ValueError, match="box x: max must be > min"):
        Box("x", (0, 0, 0), (0, 1, 1))


# Object-coverage rule (issue 14): objects that touch and change together may share a cluster.
from scd_eval.scoring import score_class_coverage, score_pair_rule  # noqa: E402


def span(kind, lo, hi):
    c = tuple((a + b) / 2 for a, b in zip(lo, hi))
    return Detection(kind, c, lo, hi, 0.001, 10)


def test_one_cluster_over_two_touching_changed_boxes_finds_both_under_coverage():
    a = Box("a", (0.0, 0.0, 0.0), (0.2, 0.2, 0.2))
    b = Box("b", (0.2, 0.0, 0.0), (0.4, 0.2, 0.2))
    one = span("exceeding", (0.0, 0.0, 0.0), (0.4, 0.2, 0.2))
    s = score_class_coverage([a, b], [], [one], 0.02)
    assert (s.tp, s.fn, s.fp) == (2, 0, 0)
    # The one-to-one rule gives the same cluster to one box only.
    s1 = score_class([a, b], [], [one], 0.02)
    assert (s1.tp, s1.fn) == (1, 1)


def test_cluster_covering_less_than_30_percent_does_not_find_the_object():
    a = Box("a", (0.0, 0.0, 0.0), (0.2, 0.2, 0.2))
    sliver = span("exceeding", (0.0, 0.0, 0.0), (0.2, 0.2, 0.05))   # 25 % of the box
    s = score_class_coverage([a], [], [sliver], 0.02)
    assert (s.tp, s.fn, s.fp) == (0, 1, 0)   # it touches the change, so it is no FP either


def test_cluster_touching_no_change_is_a_false_positive():
    a = Box("a", (0.0, 0.0, 0.0), (0.2, 0.2, 0.2))
    still = Box("u", (1.0, 0.0, 0.0), (1.2, 0.2, 0.2))
    stray = span("exceeding", (1.05, 0.05, 0.05), (1.1, 0.1, 0.1))   # 1.6 % of the unmoving box
    s = score_class_coverage([a], [still], [stray], 0.02)
    assert (s.tp, s.fn, s.fp, s.tn) == (0, 1, 1, 0)


def test_cluster_of_a_changed_object_that_also_overlaps_an_unmoving_one_keeps_its_tn():
    a = Box("a", (0.0, 0.0, 0.0), (0.2, 0.2, 0.2))
    below = Box("u", (0.0, 0.0, -0.2), (0.2, 0.2, 0.0))
    both = span("missing", (0.0, 0.0, -0.1), (0.2, 0.2, 0.2))
    s = score_class_coverage([a], [below], [both], 0.02)
    assert (s.tp, s.fp, s.tn) == (1, 0, 1)


def test_cluster_touching_an_ambiguous_object_is_neither_right_nor_wrong():
    truth = PairTruth()
    truth.ambiguous = [Box("amb", (1.0, 0.0, 0.0), (1.2, 0.2, 0.2))]
    d = span("missing", (1.05, 0.05, 0.05), (1.15, 0.15, 0.15))
    for rule in ("coverage", "one-to-one"):
        assert score_pair_rule(truth, [d], 0.02, rule)["missing"].fp == 0


def test_unknown_rule_is_refused():
    with pytest.raises(ValueError):
        score_pair_rule(PairTruth(), [], 0.02, "nearest")
