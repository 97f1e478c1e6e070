"""Hypothesis scaffolding for the fuzz tests of the file loaders.

FUZZ_EXAMPLES sets the number of examples: unset (CI), a few hundred from a fixed seed so a run
can be repeated; set (``make fuzz``: 100 000), that many from fresh randomness.
"""
import os

from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

EXAMPLES = int(os.environ.get("FUZZ_EXAMPLES", "300"))
# No deadline and no health checks: examples touch the disk, and a slow or filtered example is
# not what these tests look for.
FUZZ = settings(max_examples=EXAMPLES, deadline=None, database=None, derandomize="FUZZ_EXAMPLES" not in os.environ,
                suppress_health_check=list(HealthCheck))


def mutated(text: bytes):
    """Strategy: ``text`` with 1 to 4 spans of 0 to 3 bytes each replaced by 0 to 4 random bytes."""
    @st.composite
    def spans_replaced(draw):
        content = bytearray(text)
        for _ in range(draw(st.integers(1, 4))):
            pos = draw(st.integers(0, len(content) - 1))
            content[pos:pos + draw(st.integers(0, 3))] = draw(st.binary(max_size=4))
        return bytes(content)
    return spans_replaced()


def file_inputs(text: bytes, swapped):
    """Strategy: what a loader of files like ``text`` is fed: valid documents with values swapped
    (``swapped``, a strategy of bytes), ``text`` mutated byte by byte, and raw bytes."""
    return swapped | mutated(text) | st.binary(max_size=200)


def write_input(tmp_path_factory, name: str, content: bytes) -> str:
    """Writes one example to ``name`` in the session's base temporary directory; returns its path.

    One path for all examples: a function-scoped ``tmp_path`` is not reset between examples.
    """
    path = os.path.join(str(tmp_path_factory.getbasetemp()), name)
    with open(path, "wb") as f:
        f.write(content)
    return path
