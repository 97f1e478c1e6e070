"""Progress of long work (bag rendering, the evaluation): a tqdm bar on a terminal; in a log
(roslaunch, CI, a file) one plain status line every few seconds, never carriage-return redraws
piling up into one unreadable line."""
import sys
import time


class LineProgress:
    """tqdm's update/set_description/close, printed as plain lines at most every `every_s`."""

    def __init__(self, total, desc="", unit="step", stream=None, every_s=5.0, clock=time.monotonic):
        self.total, self.desc, self.unit = max(int(total), 0), desc, unit
        self.stream = stream if stream is not None else sys.stderr
        self.every_s, self.clock = every_s, clock
        self.done, self.start = 0, clock()
        self.last, self.postfix = None, ""

    def set_description(self, desc):
        self.desc = desc

    def set_postfix(self, **values):
        self.postfix = ", ".join(f"{k}={v}" for k, v in values.items())

    def update(self, n=1):
        self.done += n
        now = self.clock()
        if self.last is None or now - self.last >= self.every_s or self.done >= self.total:
            self.last = now
            pct = 100 * self.done // self.total if self.total else 100
            extra = f", {self.postfix}" if self.postfix else ""
            print(f"{self.desc}: {pct:3d} % ({self.done}/{self.total} {self.unit}, "
                  f"{now - self.start:.0f} s{extra})", file=self.stream, flush=True)

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class _Silent(LineProgress):
    def update(self, n=1):
        self.done += n


def progress(total, desc="", unit="step", disable=False, stream=None):
    """A bar for a terminal, plain lines for anything else, nothing when disabled."""
    stream = stream if stream is not None else sys.stderr
    if disable:
        return _Silent(total, desc, unit, stream)
    if stream.isatty():
        from tqdm import tqdm
        return tqdm(total=total, desc=desc, unit=unit, file=stream, dynamic_ncols=True, mininterval=2.0)
    return LineProgress(total, desc, unit, stream)
