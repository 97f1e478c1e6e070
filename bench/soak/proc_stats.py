"""Resident memory and CPU time of a process, read from /proc (Linux), and the growth figures a
soak run is judged by. No third-party module: the robot's image may not have psutil."""
import os

import numpy as np

_CLOCK_TICKS_HZ = os.sysconf("SC_CLK_TCK")


def rss_mib(pid, proc="/proc"):
    """Resident set size of pid [MiB], None when the process is gone."""
    try:
        with open(os.path.join(proc, str(pid), "status")) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0   # the kernel reports kB
    except (FileNotFoundError, ProcessLookupError, PermissionError):
        return None
    return None


def cpu_s(pid, proc="/proc"):
    """User + system CPU time pid has used so far [s], None when the process is gone."""
    try:
        with open(os.path.join(proc, str(pid), "stat")) as f:
            data = f.read()
    except (FileNotFoundError, ProcessLookupError, PermissionError):
        return None
    # The command name (field 2) may hold spaces and parentheses: split after its last ')'.
    fields = data[data.rindex(")") + 2:].split()
    return (int(fields[11]) + int(fields[12])) / _CLOCK_TICKS_HZ   # utime, stime (fields 14, 15)


def growth_mib_per_min(times_s, rss, warmup_s):
    """Least-squares slope of RSS over time after the warm-up [MiB/min]; None with < 3 samples."""
    t = np.asarray(times_s, dtype=float)
    r = np.asarray(rss, dtype=float)
    keep = (t >= warmup_s) & np.isfinite(r)
    if keep.sum() < 3:
        return None
    slope_per_s = np.polyfit(t[keep], r[keep], 1)[0]
    return float(slope_per_s * 60.0)


def percentile(values, q):
    """q-th percentile (0..100) of values, None when empty."""
    return float(np.percentile(values, q)) if len(values) else None
