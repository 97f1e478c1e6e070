"""Shared fixtures: a tiny hand-checkable World Model and the example supermarket."""

import copy
import os

import pytest

from wm_json_bridge.geometry import rectangle

EXAMPLE = os.path.join(
    os.path.dirname(os.path.abspath(__file__)),
    "..",
    "..",
    "..",
    "config",
    "world_model_example.json",
)


def node(id, name, parent, xyz=(0, 0, 0), rpy=(0, 0, 0), size=None, **props):
    d = {
        "id": id,
        "name": name,
        "parent": parent,
        "origin": {"xyz": list(xyz), "rpy": list(rpy)},
        "boundingVolume": None
        if size is None
        else {"polyline": rectangle(size[0], size[1]), "height": size[2]},
    }
    if props:
        d["properties"] = props
    return d


def tiny_doc():
    """World, one rack at x=1 (yaw 0), one level (1 x 0.5 x 0.4 m, centre z=0.5), one box
    0.2 x 0.2 x 0.2 m resting on the level at level-x = -0.3: world box (0.5..0.9, -0.1..0.1,
    0.3..0.5)."""
    return {
        "format": "stamina_world_model",
        "version": 0,
        "frame_id": "world",
        "nodes": [
            node("world", "world", None),
            node("rack_a", "rack", "world", xyz=(1.0, 0.0, 0.5), size=(1.2, 0.6, 1.0)),
            node(
                "rack_a_l0", "rack_level", "rack_a", xyz=(0, 0, 0.0), size=(1.0, 0.5, 0.4), level=0
            ),
            node("box_1", "box", "rack_a_l0", xyz=(-0.3, 0.0, -0.1), size=(0.2, 0.2, 0.2)),
        ],
    }


@pytest.fixture
def tiny():
    return copy.deepcopy(tiny_doc())


@pytest.fixture
def example_path():
    return os.path.abspath(EXAMPLE)
