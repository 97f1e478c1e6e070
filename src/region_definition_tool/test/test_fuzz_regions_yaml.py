"""Fuzz test of the regions YAML loader: any file gives a RegionSet or a FormatError, nothing else.

Inputs: config/regions_example.yaml with values swapped for random YAML values, its text mutated,
and raw bytes. FUZZ_EXAMPLES sets the number of examples (CI: a few hundred, fixed seed;
`make fuzz`: 100 000).
"""
import copy
import os

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from region_definition_tool.regions import load_regions
from region_definition_tool.yaml_io import FormatError
from scd_common.testing.fuzz import FUZZ, file_inputs, write_input

EXAMPLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "config", "regions_example.yaml")

with open(EXAMPLE, "rb") as _f:
    TEXT = _f.read()
DOC = yaml.safe_load(TEXT)
REGION_IDS = sorted(DOC["regions"])

YAML_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=8),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6) | st.integers(), inner, max_size=3),
    max_leaves=10)


@st.composite
def swapped(draw):
    doc = copy.deepcopy(DOC)
    where = draw(st.sampled_from(["frame_id", "regions", "region", "field", "element"]))
    region = doc["regions"][draw(st.sampled_from(REGION_IDS))]
    field = draw(st.sampled_from(["name", "center", "size", "state"]))
    if where in ("frame_id", "regions"):
        doc[where] = draw(YAML_VALUES)
    elif where == "region":
        doc["regions"][draw(st.sampled_from(REGION_IDS))] = draw(YAML_VALUES)
    elif where == "field":
        region[field] = draw(YAML_VALUES)
    else:
        region[draw(st.sampled_from(["center", "size"]))][draw(st.integers(0, 2))] = draw(YAML_VALUES)
    return yaml.safe_dump(doc).encode()


@FUZZ
@given(content=file_inputs(TEXT, swapped()))
def test_fuzz_load_regions(tmp_path_factory, content):
    path = write_input(tmp_path_factory, "fuzz_regions.yaml", content)
    try:
        regions = load_regions(path)
    except FormatError:
        return
    for region in regions:
        assert all(s > 0 for s in region.box.size)


def test_regression_non_utf8_file_is_a_format_error(tmp_path):
    """Found by the fuzz test: bytes that are not UTF-8 escaped as a UnicodeDecodeError."""
    path = tmp_path / "latin1.yaml"
    path.write_bytes(b"frame_id: w\xe9rld\nregions: {}\n")
    with pytest.raises(FormatError, match="UTF-8"):
        load_regions(str(path))
