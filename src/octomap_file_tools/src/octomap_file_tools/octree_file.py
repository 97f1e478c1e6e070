"""OctoMap's .ot (full) and .bt (binary) files: parse, validate and write them atomically.

A file is a text header (first line fixed, then `id`, `size`, `res` keywords, `#` comments,
terminated by a `data` line) followed by the raw tree body that liboctomap wrote. The body is kept
byte for byte; it is only walked to check that it is complete and matches the header's size.
"""
import errno
import math
import os
import re
from dataclasses import dataclass

from octomap_file_tools.octree_format import OctreeFormatError, count_nodes
from scd_common.atomic_io import write_atomic

FULL_HEADER = "# Octomap OcTree file"
BINARY_HEADER = "# Octomap OcTree binary file"
_CLASS_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


class OctreeFileError(ValueError):
    """A file or message that is not a valid octree: the message says what and where."""


@dataclass(frozen=True)
class Octree:
    """A serialised octree: what a .ot/.bt file and an octomap message both carry.

    :ivar tree_id: liboctomap class name, e.g. "OcTree"
    :ivar resolution: leaf edge length [m]
    :ivar binary: True for a binary (.bt) body, False for a full (.ot) body
    :ivar body: the serialised tree, exactly as liboctomap wrote it
    :ivar size: number of tree nodes in the body
    """

    tree_id: str
    resolution: float
    binary: bool
    body: bytes
    size: int


def make_octree(tree_id: str, resolution: float, binary: bool, body: bytes) -> Octree:
    """Validate a body and wrap it; used for message data.

    :raises OctreeFileError: on an id that is not a C++ class name (liboctomap's ids are; the file
        header is ASCII), a resolution that is not a positive finite number, or a body that does
        not parse.
    """
    if not _CLASS_NAME.fullmatch(tree_id or ""):
        raise OctreeFileError(f"invalid octree id {tree_id!r}: must be a class name such as 'OcTree'")
    if not (math.isfinite(resolution) and resolution > 0):
        raise OctreeFileError(f"invalid resolution {resolution!r}: must be a positive number of metres")
    try:
        size = count_nodes(body, binary, tree_id)
    except OctreeFormatError as err:
        raise OctreeFileError(str(err)) from err
    return Octree(tree_id, float(resolution), binary, bytes(body), size)


def parse_octree_bytes(data: bytes, origin: str = "<bytes>") -> Octree:
    """Parse the contents of a .ot or .bt file (the kind is told by its first line).

    :raises OctreeFileError: wrong first line, missing/invalid keywords, truncated body, or a
        node count that differs from the header's `size`.
    """
    first_end = data.find(b"\n")
    first = data[: first_end if first_end >= 0 else len(data)].decode("latin-1").rstrip("\r")
    if first.startswith(BINARY_HEADER):
        binary = True
    elif first.startswith(FULL_HEADER):
        binary = False
    else:
        raise OctreeFileError(
            f"{origin}: not an OctoMap file: first line is {first[:60]!r}, expected "
            f"{FULL_HEADER!r} or {BINARY_HEADER!r}")
    fields, body_start = _parse_header_fields(data, first_end + 1, origin)
    tree_id, resolution, size = _header_values(fields, origin)
    tree = _make_octree_from(tree_id, resolution, binary, data[body_start:], origin)
    if tree.size != size:
        raise OctreeFileError(f"{origin}: header says size {size} but the body holds {tree.size} nodes")
    return tree


def _make_octree_from(tree_id, resolution, binary, body, origin):
    """make_octree with the file name in its error messages."""
    try:
        return make_octree(tree_id, resolution, binary, body)
    except OctreeFileError as err:
        raise OctreeFileError(f"{origin}: {err}") from err


def _parse_header_fields(data: bytes, pos: int, origin: str):
    """Keyword lines up to `data`; returns ({keyword: value}, offset of the body)."""
    fields = {}
    while pos < len(data):
        end = data.find(b"\n", pos)
        if end < 0:
            break
        line = data[pos:end].decode("latin-1").strip()
        pos = end + 1
        if not line or line.startswith("#"):
            continue
        keyword, _, value = line.partition(" ")
        if keyword == "data":
            return fields, pos
        fields[keyword] = value.strip()
    raise OctreeFileError(f"{origin}: header has no 'data' line (file truncated?)")


def _header_values(fields: dict, origin: str):
    for keyword in ("id", "size", "res"):
        if keyword not in fields:
            raise OctreeFileError(f"{origin}: header lacks the '{keyword}' keyword")
    try:
        size = int(fields["size"])
        resolution = float(fields["res"])
    except ValueError as err:
        raise OctreeFileError(f"{origin}: bad header value: {err}") from err
    if size < 0:
        raise OctreeFileError(f"{origin}: negative size {size} in header")
    return fields["id"], resolution, size


def read_octree_file(path: str) -> Octree:
    """Read and validate a .ot or .bt file.

    :raises OctreeFileError: if the path is not a readable regular file or not a valid octree.
    """
    if not os.path.isfile(path):
        raise OctreeFileError(f"{path}: not a file")
    try:
        with open(path, "rb") as stream:
            data = stream.read()
    except OSError as err:
        raise OctreeFileError(f"{path}: cannot read: {err.strerror}") from err
    return parse_octree_bytes(data, origin=path)


def serialise_octree(tree: Octree) -> bytes:
    """The file bytes of `tree`, in the layout liboctomap writes and reads."""
    header = BINARY_HEADER if tree.binary else FULL_HEADER
    text = (f"{header}\n# (written by octomap_file_tools)\n#\n"
            f"id {tree.tree_id}\nsize {tree.size}\nres {tree.resolution!r}\ndata\n")
    return text.encode("ascii") + tree.body


def write_octree_file(path: str, tree: Octree) -> None:
    """Write `tree` to `path` atomically: a reader sees the old file or the whole new one.

    :raises OctreeFileError: if the extension does not match the tree kind (.bt binary, .ot full)
        or the directory is missing or not writable.
    :raises OSError: if the disk is full or fails (the old file is then left as it was).
    """
    expected = ".bt" if tree.binary else ".ot"
    if os.path.splitext(path)[1].lower() != expected:
        raise OctreeFileError(f"{path}: a {'binary' if tree.binary else 'full'} tree must go to a {expected} file")
    directory = os.path.dirname(os.path.abspath(path))
    try:
        write_atomic(path, serialise_octree(tree))
    except OSError as err:
        # A directory that cannot take the file is bad input; a full or failing disk stays an OSError.
        if err.errno in (errno.ENOENT, errno.ENOTDIR, errno.EACCES, errno.EPERM, errno.EROFS):
            raise OctreeFileError(f"{path}: cannot write in {directory}: {err.strerror}") from err
        raise
