"""Fuzz test of the PCD reader: any file gives arrays or a PcdError, never another exception.

FUZZ_EXAMPLES sets the number of examples (CI: a few hundred, fixed seed; `make fuzz`: 100 000).
"""
import os

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from scd_common.pcd import PcdError, read_pcd_fields, write_pcd
from scd_common.testing.fuzz import FUZZ, write_input


_KEYS = ["VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"]
_WORDS = ["x", "y", "z", "rgb", "_", "F", "U", "I", "1", "2", "4", "8", "0", "-1", "3", "4294967295",
          "ascii", "binary", "binary_compressed", "0.7", "nan"]


@st.composite
def pcd_files(draw):
    """Headers built from PCD keywords and values (so the body parsers are reached), then any body."""
    lines = []
    for key in draw(st.lists(st.sampled_from(_KEYS), max_size=12)):
        words = draw(st.lists(st.sampled_from(_WORDS) | st.text(max_size=4), max_size=5))
        lines.append(" ".join([key] + words))
    if draw(st.booleans()):
        lines.append("DATA " + draw(st.sampled_from(["ascii", "binary", "binary_compressed"])))
    body = draw(st.binary(max_size=256) | st.text(alphabet="0123456789 .-e\nnaif", max_size=200).map(str.encode))
    return ("\n".join(lines) + "\n").encode("latin-1", errors="replace") + body


def _valid_files():
    """What write_pcd writes, ascii and binary, 0 to 3 points: the seeds the mutations start from."""
    import tempfile

    seeds = []
    with tempfile.TemporaryDirectory() as directory:
        path = os.path.join(directory, "seed.pcd")
        for n in range(4):
            for binary in (False, True):
                write_pcd(path, np.arange(3 * n, dtype=np.float32).reshape(n, 3), binary=binary)
                with open(path, "rb") as f:
                    seeds.append(f.read())
    return seeds


SEEDS = _valid_files()


@FUZZ
@given(data=st.data())
def test_fuzz_read_pcd_fields(tmp_path_factory, data):
    kind = data.draw(st.sampled_from(["structured", "mutated", "raw"]))
    if kind == "structured":
        content = data.draw(pcd_files())
    elif kind == "mutated":
        content = bytearray(data.draw(st.sampled_from(SEEDS)))
        for _ in range(data.draw(st.integers(1, 4))):
            if content:
                content[data.draw(st.integers(0, len(content) - 1))] = data.draw(st.integers(0, 255))
        content = bytes(content[: data.draw(st.integers(0, len(content)))])
    else:
        content = data.draw(st.binary(max_size=512))
    path = write_input(tmp_path_factory, "fuzz.pcd", content)
    try:
        fields, width, height = read_pcd_fields(path)
    except PcdError:
        return
    for name in ("x", "y", "z"):
        assert name in fields
