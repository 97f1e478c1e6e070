"""make eval's progress in a log: plain lines every 5 %, no carriage returns."""
import io
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from run_eval import PlainProgress  # noqa: E402


def test_plain_progress_prints_a_line_every_five_percent_and_no_carriage_return():
    out = io.StringIO()
    p = PlainProgress(200, stream=out)
    for i in range(200):
        p.tick(f"step {i}")
    lines = out.getvalue().splitlines()
    assert "\r" not in out.getvalue()
    assert len(lines) == 21                      # 0 %, 5 %, ..., 100 %
    assert lines[-1].startswith("run_eval: 100 % (200/200)")
