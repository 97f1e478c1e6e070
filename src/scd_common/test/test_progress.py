"""Progress in a log: plain lines every few seconds and at the end, no carriage returns."""
import io

from scd_common.progress import LineProgress, progress


class FakeClock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


def test_a_log_gets_a_line_every_few_seconds_and_one_at_the_end_without_carriage_returns():
    out, clock = io.StringIO(), FakeClock()
    bar = LineProgress(100, "render", "frame", stream=out, every_s=5.0, clock=clock)
    for _ in range(100):
        clock.t += 0.2          # 20 s in all
        bar.update(1)
    lines = out.getvalue().splitlines()
    assert "\r" not in out.getvalue()
    assert 4 <= len(lines) <= 6                     # the first, one per 5 s, the last
    assert lines[-1].startswith("render: 100 % (100/100 frame")


def test_progress_on_a_stream_that_is_not_a_terminal_is_plain_lines():
    out = io.StringIO()
    with progress(3, "x", stream=out) as bar:
        for _ in range(3):
            bar.update(1)
    assert "\r" not in out.getvalue() and "100 %" in out.getvalue()
    quiet = io.StringIO()
    bar = progress(3, "x", disable=True, stream=quiet)
    bar.update(3)
    assert quiet.getvalue() == ""
