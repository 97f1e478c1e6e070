"""Resident memory and CPU time of a process, read from /proc (Linux), and the growth figures a
soak run is judged by. No third-party module: the robot's image may not have psutil."""
import os
import socket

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


def free_port():
    """A TCP port nothing listens on now (for a private roscore)."""
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def node_pids(caller, names=None):
    """{node name: pid} of the nodes that are up (`names`, or every node the master knows), asked
    over each node's XML-RPC API; caller is this process's name towards the nodes."""
    import xmlrpc.client

    import rosgraph
    import rosnode
    master = rosgraph.Master(caller)
    pids = {}
    for name in (rosnode.get_node_names() if names is None else names):
        try:
            uri = rosnode.get_api_uri(master, name, skip_cache=True)
            if uri:
                code, _, pid = xmlrpc.client.ServerProxy(uri).getPid(caller)
                if code == 1:
                    pids[name] = int(pid)
        except (OSError, rosnode.ROSNodeIOException, xmlrpc.client.Error):
            pass
    return pids
