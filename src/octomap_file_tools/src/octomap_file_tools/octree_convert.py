"""Convert between binary (.bt) and full (.ot) OcTree bodies the way liboctomap does.

binary -> full: leaves get the clamping log-odds (occupied -> max, free -> min) and inner nodes the
maximum of their children, as OcTree::readBinary + updateInnerOccupancy leave them.
full -> binary: leaves are classified by the occupancy threshold, then children that are all
present, all leaves and all of one class are merged, as OcTree::writeBinary's toMaxLikelihood +
prune do, so the result is byte-identical to liboctomap's.
Only the plain OcTree class is supported; liboctomap's default sensor model is assumed, because a
body does not carry its thresholds.
"""
import math
import struct

from octomap_file_tools.octree_file import Octree, OctreeFileError, make_octree

DEFAULT_CLAMPING_MAX = 0.971
DEFAULT_CLAMPING_MIN = 0.1192
DEFAULT_OCCUPANCY = 0.5

_FREE, _OCCUPIED, _INNER = 1, 2, 3  # 2-bit child codes of a binary record (00 = unknown)
_FLOAT = struct.Struct("<f")


def _logodds(p: float) -> float:
    return math.log(p / (1.0 - p))


class _Node:
    __slots__ = ("children", "logodds")

    def __init__(self):
        self.children = [None] * 8
        self.logodds = 0.0


def _read_binary(body: bytes):
    """Parse a binary body into a _Node tree; leaves carry the clamping log-odds."""
    occupied, free = _FLOAT.unpack(_FLOAT.pack(_logodds(DEFAULT_CLAMPING_MAX)))[0], \
        _FLOAT.unpack(_FLOAT.pack(_logodds(DEFAULT_CLAMPING_MIN)))[0]
    pos = 0

    def read(node):
        nonlocal pos
        codes = body[pos] | (body[pos + 1] << 8)
        pos += 2
        inner = []
        for i in range(8):
            code = (codes >> (2 * i)) & 0b11
            if code == 0:
                continue
            child = _Node()
            node.children[i] = child
            if code == _INNER:
                inner.append(child)
            else:
                child.logodds = occupied if code == _OCCUPIED else free
        for child in inner:
            read(child)
        node.logodds = max(c.logodds for c in node.children if c is not None) if any(node.children) else 0.0

    root = _Node()
    read(root)
    return root


def _write_full(root, out: bytearray):
    def write(node):
        out.extend(_FLOAT.pack(node.logodds))
        out.append(sum(1 << i for i, c in enumerate(node.children) if c is not None))
        for child in node.children:
            if child is not None:
                write(child)

    write(root)


def binary_to_full(tree: Octree) -> Octree:
    """Full-data (.ot) OcTree equivalent to a binary tree. :raises OctreeFileError: not binary/OcTree."""
    _require(tree, binary=True)
    out = bytearray()
    if tree.body:
        _write_full(_read_binary(tree.body), out)
    return make_octree(tree.tree_id, tree.resolution, False, bytes(out))


def _read_full_classes(body: bytes):
    """Parse a full body into nested lists: a leaf is _FREE/_OCCUPIED, an inner node a list of 8."""
    threshold = _logodds(DEFAULT_OCCUPANCY)
    pos = 0

    def read():
        nonlocal pos
        logodds = _FLOAT.unpack_from(body, pos)[0]
        bits = body[pos + 4]
        pos += 5
        if not bits:
            return _OCCUPIED if logodds >= threshold else _FREE
        return [read() if bits & (1 << i) else None for i in range(8)]

    return read()


def _prune(node):
    """Bottom-up merge of 8 equal leaf children into their parent (liboctomap's prune)."""
    if not isinstance(node, list):
        return node
    children = [_prune(c) for c in node]
    first = children[0]
    if first is not None and not isinstance(first, list) and all(c == first for c in children):
        return first
    return children


def _write_binary(node, out: bytearray):
    codes = 0
    for i, child in enumerate(node):
        if child is not None:
            codes |= (_INNER if isinstance(child, list) else child) << (2 * i)
    out += bytes((codes & 0xFF, codes >> 8))
    for child in node:
        if isinstance(child, list):
            _write_binary(child, out)


def full_to_binary(tree: Octree) -> Octree:
    """Binary (.bt) OcTree equivalent to a full tree. :raises OctreeFileError: not full/OcTree."""
    _require(tree, binary=False)
    out = bytearray()
    if tree.body:
        root = _prune(_read_full_classes(tree.body))
        # A root that collapsed to one leaf still needs a record; liboctomap never prunes the root.
        _write_binary(root if isinstance(root, list) else [root] * 8, out)
    return make_octree(tree.tree_id, tree.resolution, True, bytes(out))


def _require(tree: Octree, binary: bool):
    if tree.tree_id != "OcTree":
        raise OctreeFileError(f"conversion between .bt and .ot supports OcTree only, not {tree.tree_id}")
    if tree.binary != binary:
        raise OctreeFileError("tree is already " + ("binary" if tree.binary else "full"))


def convert(tree: Octree, binary: bool) -> Octree:
    """`tree` as a binary (True) or full (False) body, converting only when needed."""
    if tree.binary == binary:
        return tree
    return full_to_binary(tree) if binary else binary_to_full(tree)
