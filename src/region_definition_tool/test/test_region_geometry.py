"""Box maths behind the two tools: corners <-> centre/size and the corner-scaling rule."""
import math

import pytest

from region_definition_tool.geometry import Box, GeometryError


def test_corners_to_center_and_size_in_any_order():
    box = Box.from_corners((2.0, -1.0, 0.5), (0.0, 1.0, 0.0))
    assert box.center == pytest.approx((1.0, 0.0, 0.25))
    assert box.size == pytest.approx((2.0, 2.0, 0.5))
    assert box.min == pytest.approx((0.0, -1.0, 0.0))
    assert box.max == pytest.approx((2.0, 1.0, 0.5))


def test_center_size_to_corners_round_trip():
    box = Box((0.3, -0.2, 1.1), (0.6, 0.4, 0.2))
    again = Box.from_min_max(box.min, box.max)
    assert again.center == pytest.approx(box.center)
    assert again.size == pytest.approx(box.size)
    assert box.volume_m3 == pytest.approx(0.048)


def test_scaling_by_corner_keeps_the_opposite_corner():
    box = Box((1.0, 1.0, 1.0), (1.0, 1.0, 1.0))
    scaled = box.scaled_to_corner((2.5, 1.2, 3.0))
    assert scaled.min == pytest.approx(box.min)
    assert scaled.max == pytest.approx((2.5, 1.2, 3.0))
    assert scaled.size == pytest.approx((2.0, 0.7, 2.5))


def test_scaling_past_the_opposite_corner_clamps_to_min_size():
    box = Box((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
    scaled = box.scaled_to_corner((-3.0, 0.2, 0.5), min_size_m=0.05)
    assert scaled.min == pytest.approx(box.min)
    assert scaled.size == pytest.approx((0.05, 0.7, 1.0))


def test_moving_keeps_size():
    box = Box((0, 0, 0), (1, 2, 3)).moved_to((5, 5, 5))
    assert box.size == pytest.approx((1, 2, 3))
    assert box.min == pytest.approx((4.5, 4.0, 3.5))


@pytest.mark.parametrize("center,size", [
    ((0, 0, 0), (1, 0, 1)),
    ((0, 0, 0), (1, -1, 1)),
    ((0, 0), (1, 1, 1)),
    ((0, math.nan, 0), (1, 1, 1)),
    ((0, "a", 0), (1, 1, 1)),
])
def test_malformed_boxes_are_rejected(center, size):
    with pytest.raises(GeometryError):
        Box(center, size)


def test_flat_corner_pair_is_rejected():
    with pytest.raises(GeometryError, match="max must be > min"):
        Box.from_corners((0, 0, 0), (1, 1, 0))
