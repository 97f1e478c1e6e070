"""scd_common.boxes: construction rules, corner maths and the overlap tests the tools rely on."""
import math

import pytest

from scd_common.boxes import Box, BoxError


def test_corners_in_any_order_give_centre_and_size():
    box = Box.from_corners((2.0, -1.0, 0.5), (0.0, 1.0, 0.0))
    assert box.center == pytest.approx((1.0, 0.0, 0.25))
    assert box.size == pytest.approx((2.0, 2.0, 0.5))
    assert box.min == (0.0, -1.0, 0.0) and box.max == (2.0, 1.0, 0.5)


def test_center_size_round_trip_and_volume():
    box = Box.from_center_size((0.3, -0.2, 1.1), (0.6, 0.4, 0.2))
    assert box.center == pytest.approx((0.3, -0.2, 1.1))
    assert box.size == pytest.approx((0.6, 0.4, 0.2))
    assert box.volume_m3 == pytest.approx(0.048)


def test_of_points_bounds_every_point():
    box = Box.of_points([[0, 0, 0], [1, -2, 3], [0.5, 1, -1]])
    assert box.min == (0.0, -2.0, -1.0) and box.max == (1.0, 1.0, 3.0)
    with pytest.raises(BoxError, match="no points"):
        Box.of_points([])


@pytest.mark.parametrize("lo,hi,message", [
    ((0, 0, 0), (1, 0, 1), "max must be > min"),
    ((0, 0, 0), (1, -1, 1), "max must be > min"),
    ((0, 0), (1, 1, 1), "3 elements"),
    ((0, math.nan, 0), (1, 1, 1), "finite"),
    ((0, "a", 0), (1, 1, 1), "3 numbers"),
])
def test_malformed_or_flat_boxes_are_refused(lo, hi, message):
    with pytest.raises(BoxError, match=message):
        Box(lo, hi)


def test_non_positive_size_is_refused_by_name():
    with pytest.raises(BoxError, match="size must be > 0"):
        Box.from_center_size((0, 0, 0), (1, 0, 1))
    assert issubclass(BoxError, ValueError)


def test_contains_and_touches_count_borders_and_margin():
    box = Box((0, 0, 0), (1, 1, 1))
    assert box.contains((1.0, 0.5, 0.0)) and not box.contains((1.01, 0.5, 0.5))
    assert box.contains((1.01, 0.5, 0.5), margin_m=0.02)
    face = Box((1, 0, 0), (2, 1, 1))
    assert box.touches(face) and not box.overlaps(face)
    gap = Box((1.05, 0, 0), (2, 1, 1))
    assert not box.touches(gap) and box.touches(gap, margin_m=0.06)


def test_intersection_overlap_and_coverage():
    a = Box((0, 0, 0), (2, 2, 2))
    b = Box((1, 1, 1), (3, 3, 3))
    assert a.intersection(b) == Box((1, 1, 1), (2, 2, 2))
    assert a.overlap_volume_m3(b) == pytest.approx(1.0)
    assert a.coverage(b) == pytest.approx(1.0 / 8.0)
    assert a.overlaps(b)
    far = Box((5, 5, 5), (6, 6, 6))
    assert a.intersection(far) is None and a.overlap_volume_m3(far) == 0.0 and a.coverage(far) == 0.0


def test_other_may_be_anything_with_min_and_max():
    class Bounds:
        min, max = (0.5, 0.5, 0.5), (0.5, 0.5, 0.5)  # flat, as a one-point detection can be
    box = Box((0, 0, 0), (1, 1, 1))
    assert box.touches(Bounds()) and box.intersection(Bounds()) is None


def test_grown_and_shrunk_until_nothing_is_left():
    box = Box((0, 0, 0), (1, 1, 0.1))
    assert box.grown(0.5) == Box((-0.5, -0.5, -0.5), (1.5, 1.5, 0.6))
    assert box.grown(-0.02).size == pytest.approx((0.96, 0.96, 0.06))
    assert box.grown(-0.05) is None


def test_distance_is_zero_inside_and_euclidean_outside():
    box = Box((0, 0, 0), (1, 1, 1))
    assert box.distance_to((0.5, 0.5, 0.5)) == 0.0
    assert box.distance_to((4.0, 5.0, 0.5)) == pytest.approx(5.0)


def test_moving_and_translating_keep_size():
    box = Box.from_center_size((0, 0, 0), (1, 2, 3)).moved_to((5, 5, 5))
    assert box.size == pytest.approx((1, 2, 3)) and box.min == pytest.approx((4.5, 4.0, 3.5))
    assert box.translated((1, 0, 0)).min == pytest.approx((5.5, 4.0, 3.5))


def test_scaling_by_corner_keeps_the_min_corner_and_clamps():
    box = Box((0.5, 0.5, 0.5), (1.5, 1.5, 1.5))
    scaled = box.scaled_to_corner((2.5, 1.2, 3.0), min_size_m=0.01)
    assert scaled.min == box.min and scaled.max == pytest.approx((2.5, 1.2, 3.0))
    clamped = box.scaled_to_corner((-3.0, 0.7, 1.0), min_size_m=0.05)
    assert clamped.size == pytest.approx((0.05, 0.2, 0.5))
    with pytest.raises(BoxError, match="min_size_m"):
        box.scaled_to_corner((2, 2, 2), min_size_m=0.0)
