"""Reads liboctomap full tree bodies (the data of an octomap_compat_msgs/Octomap with binary false,
the body of a .ot file) without liboctomap: enough for the live bench to look at a box of a map.

Body layout (AbstractOcTree::writeData): per node a float32 log-odds, then a byte whose bit i says
child i follows, depth first; the root covers 2^16 leaves per axis, centred on key 32768.
"""
import math
import struct

TREE_DEPTH = 16
TREE_MAX_KEY = 1 << 15


def logit(p):
    return math.log(p / (1.0 - p))


def leaves_in_box(body, resolution, lo, hi):
    """Leaves of the body whose cube overlaps the box [lo, hi] [m].

    :returns: list of (centre (x, y, z) [m], edge [m], log_odds)
    :raises ValueError: on a truncated body or trailing bytes
    """
    out = []
    pos = _walk(body, 0, 0, (0, 0, 0), resolution, lo, hi, out)
    if pos != len(body):
        raise ValueError("full body has %d trailing bytes" % (len(body) - pos))
    return out


def _walk(body, pos, depth, first, resolution, lo, hi, out):
    # Every subtree must be read to find where the next one starts; only those in the box are kept.
    if pos + 5 > len(body):
        raise ValueError("full body truncated at byte %d" % pos)
    (log_odds,) = struct.unpack_from("<f", body, pos)
    children = body[pos + 4]
    pos += 5
    size = 1 << (TREE_DEPTH - depth)
    if children == 0:
        if _overlaps(first, size, resolution, lo, hi):
            centre = tuple((f + size / 2.0 - TREE_MAX_KEY) * resolution for f in first)
            out.append((centre, size * resolution, log_odds))
        return pos
    half = size // 2
    for i in range(8):
        if children & (1 << i):
            child = tuple(first[a] + half * ((i >> a) & 1) for a in range(3))
            pos = _walk(body, pos, depth + 1, child, resolution, lo, hi, out)
    return pos


def _overlaps(first, size, resolution, lo, hi):
    return all(
        (first[a] - TREE_MAX_KEY) * resolution < hi[a] and (first[a] + size - TREE_MAX_KEY) * resolution > lo[a]
        for a in range(3)
    )


def write_ot(path, body, resolution):
    """Writes the body as a .ot file (the header liboctomap's AbstractOcTree::read expects)."""
    with open(path, "wb") as f:
        f.write(b"# Octomap OcTree file\nid OcTree\nsize %d\nres %r\ndata\n" % (len(body) // 5, resolution))
        f.write(body)
