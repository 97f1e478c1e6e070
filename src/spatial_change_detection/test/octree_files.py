"""Writes OctoMap .bt/.ot files from voxel boxes, in pure Python (test helper, not a test).

An encoder independent of liboctomap, so the tests also check that our C++ readers follow the
published file formats. Trees are written unpruned; liboctomap reads them as they are.
"""
import math
import struct

TREE_DEPTH = 16
KEY_OFFSET = 32768
OCCUPIED_LOG_ODDS = 2.0
FREE_LOG_ODDS = -2.0


def voxels_in_box(res, lo, hi, occupied, voxels):
    """Marks every voxel whose centre is in [lo, hi) (metres) as occupied (True) or free."""
    ranges = [range(int(math.floor(lo[i] / res + 0.5)), int(math.floor(hi[i] / res + 0.5))) for i in range(3)]
    for ix in ranges[0]:
        for iy in ranges[1]:
            for iz in ranges[2]:
                voxels[(ix + KEY_OFFSET, iy + KEY_OFFSET, iz + KEY_OFFSET)] = occupied
    return voxels


def _build(voxels):
    root = {}
    for key, occupied in voxels.items():
        node = root
        for level in range(TREE_DEPTH):
            bit = TREE_DEPTH - 1 - level
            pos = ((key[0] >> bit) & 1) | (((key[1] >> bit) & 1) << 1) | (((key[2] >> bit) & 1) << 2)
            if level == TREE_DEPTH - 1:
                node[pos] = occupied
            else:
                node = node.setdefault(pos, {})
    return root


def _binary_node(node, out):
    codes = 0
    for pos in range(8):
        child = node.get(pos)
        if isinstance(child, dict):
            code = 0b11
        elif child is None:
            code = 0b00
        else:
            code = 0b10 if child else 0b01  # bit 2*pos+1 = occupied leaf, bit 2*pos = free leaf
        codes |= code << (2 * pos)
    out += struct.pack("<H", codes)
    for pos in range(8):
        if isinstance(node.get(pos), dict):
            _binary_node(node[pos], out)


def _full_node(node, out, log_odds):
    """Writes the node; its value is the max of its children's, as liboctomap keeps inner nodes."""
    if not isinstance(node, dict):
        out += struct.pack("<fB", log_odds[node], 0)
        return
    start = len(out)
    out += b"\0" * 5  # value and child bits, filled in below
    values, bits = [], 0
    for pos in range(8):
        if pos in node:
            bits |= 1 << pos
            child = node[pos]
            values.append(_full_value(child, log_odds))
            _full_node(child, out, log_odds)
    out[start:start + 5] = struct.pack("<fB", max(values), bits)


def _full_value(node, log_odds):
    if not isinstance(node, dict):
        return log_odds[node]
    return max(_full_value(child, log_odds) for child in node.values())


def tree_body(voxels, binary, occupied_log_odds=OCCUPIED_LOG_ODDS, free_log_odds=FREE_LOG_ODDS):
    """The serialised tree without file header (an Octomap message's data): binary or full.
    The full format carries the leaves' log-odds (the binary one only free / occupied)."""
    body = bytearray()
    if binary:
        _binary_node(_build(voxels), body)
    else:
        _full_node(_build(voxels), body, {True: occupied_log_odds, False: free_log_odds})
    return bytes(body)


def _node_count(node):
    if not isinstance(node, dict):
        return 1
    return 1 + sum(_node_count(child) for child in node.values())


def write_tree(path, res, voxels):
    """Writes voxels ({(kx, ky, kz): occupied}) as .bt (binary) or .ot (full) by extension."""
    binary = str(path).endswith(".bt")
    title = "# Octomap OcTree binary file" if binary else "# Octomap OcTree file"
    # liboctomap's `size` counts every node, inner ones too (octomap_file_tools checks it).
    header = "%s\nid OcTree\nsize %d\nres %r\ndata\n" % (title, _node_count(_build(voxels)), res)
    with open(path, "wb") as f:
        f.write(header.encode() + tree_body(voxels, binary))
