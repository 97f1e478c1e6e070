"""Fuzz test of the .ot/.bt parser: any bytes give an Octree or an OctreeFileError, nothing else.

Seeds are files liboctomap wrote (fuzz/corpus/octree_{bt,ot}/, the first line put back), mutated
byte by byte. FUZZ_EXAMPLES sets the number of examples (CI: a few hundred, fixed seed;
`make fuzz`: 100 000).
"""
import glob
import os

import pytest
from hypothesis import given
from hypothesis import strategies as st

from octomap_file_tools.octree_file import (BINARY_HEADER, FULL_HEADER, OctreeFileError, parse_octree_bytes,
                                            serialise_octree)
from scd_common.testing.fuzz import FUZZ

CORPUS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "fuzz", "corpus")


def _seeds():
    seeds = []
    for kind, first_line in (("octree_bt", BINARY_HEADER), ("octree_ot", FULL_HEADER)):
        for path in sorted(glob.glob(os.path.join(CORPUS, kind, "seed_*"))):
            with open(path, "rb") as f:
                seeds.append(first_line.encode() + b"\n" + f.read())
    return seeds


SEEDS = _seeds()


@st.composite
def mutated(draw):
    content = bytearray(draw(st.sampled_from(SEEDS)))
    for _ in range(draw(st.integers(1, 6))):
        op = draw(st.sampled_from(["set", "insert", "delete"]))
        pos = draw(st.integers(0, len(content)))
        if op == "set" and pos < len(content):
            content[pos] = draw(st.integers(0, 255))
        elif op == "insert":
            content[pos:pos] = draw(st.binary(min_size=1, max_size=8))
        else:
            del content[pos:pos + draw(st.integers(1, 8))]
    return bytes(content)


@st.composite
def headers(draw):
    first = draw(st.sampled_from([BINARY_HEADER, FULL_HEADER]))
    keys = draw(st.lists(st.sampled_from(["id", "size", "res", "data", "#"]) | st.text(max_size=5), max_size=6))
    values = st.sampled_from(["OcTree", "ColorOcTree", "OcTreeStamped", "0", "-1", "1e400", "nan", "0.1", "3"])
    lines = [f"{k} {draw(values | st.text(max_size=6))}" for k in keys]
    return (first + "\n" + "\n".join(lines) + "\ndata\n").encode("utf-8") + draw(st.binary(max_size=64))


def test_seeds_are_present():
    assert len(SEEDS) >= 4, f"no octree seeds found in {CORPUS}"


@FUZZ
@given(content=mutated() | headers() | st.binary(max_size=256))
def test_fuzz_parse_octree_bytes(content):
    try:
        tree = parse_octree_bytes(content)
    except OctreeFileError:
        return
    assert tree.resolution > 0
    # What it accepts it writes back as a file it reads the same way.
    assert parse_octree_bytes(serialise_octree(tree)) == tree


def test_regression_stamped_full_file_from_liboctomap_is_read():
    """OcTreeStamped records hold the log-odds only (liboctomap does not write the stamp): a real
    .ot of liboctomap's was refused as truncated when the reader expected 8 payload bytes."""
    with open(os.path.join(CORPUS, "octree_ot", "seed_stamped.ot"), "rb") as f:
        tree = parse_octree_bytes(FULL_HEADER.encode() + b"\n" + f.read())
    assert tree.tree_id == "OcTreeStamped"
    assert tree.size == 33


def test_regression_non_ascii_id_is_refused():
    """Found by the fuzz test: an id like '\\x80cTree' was accepted, and writing the tree back then
    raised UnicodeEncodeError (the header is ASCII); liboctomap has no such class either."""
    content = (BINARY_HEADER + "\nid \x80cTree\nsize 0\nres 0.1\ndata\n").encode("latin-1")
    with pytest.raises(OctreeFileError, match="invalid octree id"):
        parse_octree_bytes(content)
