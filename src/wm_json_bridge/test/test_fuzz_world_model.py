"""Fuzz test of the World Model JSON loader: any file gives a WorldModel or a WorldModelError.

Inputs: the example World Model with values swapped for random JSON, its text mutated byte by
byte, and raw text. FUZZ_EXAMPLES sets the number of examples (CI: a few hundred, fixed seed;
`make fuzz`: 100 000).
"""
import copy
import json
import os

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import EXAMPLE
from wm_json_bridge.model import WorldModel, WorldModelError

EXAMPLES = int(os.environ.get("FUZZ_EXAMPLES", "300"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None, derandomize="FUZZ_EXAMPLES" not in os.environ,
                suppress_health_check=list(HealthCheck))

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


@st.composite
def mutated(draw):
    content = bytearray(TEXT)
    for _ in range(draw(st.integers(1, 4))):
        pos = draw(st.integers(0, len(content) - 1))
        content[pos:pos + draw(st.integers(0, 3))] = draw(st.binary(max_size=4))
    return bytes(content)


@FUZZ
@given(content=swapped() | mutated() | st.binary(max_size=200))
def test_fuzz_world_model_load(tmp_path_factory, content):
    path = os.path.join(str(tmp_path_factory.getbasetemp()), "fuzz_wm.json")
    with open(path, "wb") as f:
        f.write(content)
    try:
        model = WorldModel.load(path)
    except WorldModelError:
        return
    for node_id in model.ids():
        model.world_transform(node_id)
