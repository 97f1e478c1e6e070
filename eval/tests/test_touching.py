"""Touching changes: changed objects whose surfaces touch count as one group."""
import numpy as np

from scd_eval.touching import connected_groups


def block(lo, hi, step=0.01):
    axes = [np.arange(a, b, step) for a, b in zip(lo, hi)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3) + 1e-4


def test_objects_in_neighbouring_voxels_form_one_group():
    a = block((0.0, 0, 0), (0.04, 0.04, 0.04))
    b = block((0.04, 0, 0), (0.08, 0.04, 0.04))
    assert connected_groups([a, b], 0.02) == 1


def test_objects_one_empty_voxel_apart_are_two_groups():
    a = block((0.0, 0, 0), (0.04, 0.04, 0.04))
    b = block((0.06, 0, 0), (0.10, 0.04, 0.04))
    assert connected_groups([a, b], 0.02) == 2


def test_a_middle_object_joins_its_neighbours_and_nan_points_are_ignored():
    a = block((0.0, 0, 0), (0.04, 0.04, 0.04))
    b = block((0.04, 0, 0), (0.08, 0.04, 0.04))
    c = np.vstack([block((0.08, 0.04, 0.04), (0.12, 0.08, 0.08)), [[np.nan, 0, 0]]])   # diagonal
    far = block((1.0, 1, 1), (1.04, 1.04, 1.04))
    assert connected_groups([a, b, c, far], 0.02) == 2
    assert connected_groups([], 0.02) == 0
