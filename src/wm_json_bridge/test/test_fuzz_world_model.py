"""Fuzz test of the World Model JSON loader: any file gives a WorldModel or a WorldModelError.

Inputs: the example World Model with values swapped for random JSON, its text mutated byte by
byte, and raw text. FUZZ_EXAMPLES sets the number of examples (CI: a few hundred, fixed seed;
`make fuzz`: 100 000).
"""
import copy
import json

from hypothesis import given
from hypothesis import strategies as st

from conftest import EXAMPLE
from scd_common.testing.fuzz import FUZZ, file_inputs, write_input
from wm_json_bridge.model import WorldModel, WorldModelError

with open(EXAMPLE, encoding="utf-8") as _f:
    DOC = json.load(_f)
TEXT = json.dumps(DOC).encode()

JSON_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6), inner, max_size=4),
    max_leaves=12)


def _paths(value, prefix=()):
    """Every (container, key) inside a parsed document."""
    items = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(value, list) else []
    for key, child in items:
        yield prefix + (key,)
        yield from _paths(child, prefix + (key,))


PATHS = list(_paths(DOC))


@st.composite
def swapped(draw):
    doc = copy.deepcopy(DOC)
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(PATHS))
        parent = doc
        try:
            for key in path[:-1]:
                parent = parent[key]
            parent[path[-1]] = draw(JSON_VALUES)
        except (KeyError, IndexError, TypeError):
            pass  # an earlier swap replaced a container on this path
    return json.dumps(doc).encode()


@FUZZ
@given(content=file_inputs(TEXT, swapped()))
def test_fuzz_world_model_load(tmp_path_factory, content):
    path = write_input(tmp_path_factory, "fuzz_wm.json", content)
    try:
        model = WorldModel.load(path)
    except WorldModelError:
        return
    for node_id in model.ids():
        model.world_transform(node_id)
