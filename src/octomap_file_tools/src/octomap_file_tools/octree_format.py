"""Walk OctoMap's serialised tree bodies to count nodes and find where a body ends.

Both bodies are pre-order traversals of fixed-size records, so a single counter of records still
to read replaces recursion: that keeps multi-million-node maps fast and the stack flat.
"""

#: Bytes of payload before the child bitset in a full (.ot) record, by tree class. The payload is
#: what each node class's writeData() emits: float log-odds, plus RGB for ColorOcTree. OcTreeStamped
#: keeps its time stamp out of the file (its node class does not override writeData).
FULL_PAYLOAD_BYTES = {"OcTree": 4, "ColorOcTree": 7, "OcTreeStamped": 4}


class OctreeFormatError(ValueError):
    """A tree body that does not parse: truncated, trailing bytes, or an unsupported class."""


def _binary_tables():
    """Per byte of a binary child record: how many of its 4 children exist, how many are inner."""
    existing, inner = [], []
    for byte in range(256):
        pairs = [(byte >> (2 * i)) & 0b11 for i in range(4)]
        existing.append(sum(1 for p in pairs if p != 0))
        inner.append(sum(1 for p in pairs if p == 0b11))
    return existing, inner


_BINARY_EXISTING, _BINARY_INNER = _binary_tables()
_POPCOUNT = [bin(b).count("1") for b in range(256)]


def count_binary_nodes(body: bytes) -> int:
    """Number of tree nodes in a binary body (OcTree::writeBinaryData output).

    Each inner node is two bytes holding 2 bits per child (00 unknown, 01 occupied leaf, 10 free
    leaf, 11 inner node); only inner children get records of their own.
    :raises OctreeFormatError: if the body is truncated or longer than the tree it encodes.
    """
    if not body:
        return 0
    nodes, pending, pos = 1, 1, 0
    size = len(body)
    while pending:
        if pos + 2 > size:
            raise OctreeFormatError(f"binary tree body truncated at byte {size} ({pending} node records missing)")
        low, high = body[pos], body[pos + 1]
        pos += 2
        pending += _BINARY_INNER[low] + _BINARY_INNER[high] - 1
        nodes += _BINARY_EXISTING[low] + _BINARY_EXISTING[high]
    if pos != size:
        raise OctreeFormatError(f"{size - pos} trailing bytes after a binary tree body of {pos} bytes")
    return nodes


def count_full_nodes(body: bytes, tree_id: str) -> int:
    """Number of tree nodes in a full body (AbstractOcTree::writeData output) of class `tree_id`.

    :raises OctreeFormatError: if the class is not one whose record size we know, or the body is
        truncated or has trailing bytes.
    """
    if tree_id not in FULL_PAYLOAD_BYTES:
        raise OctreeFormatError(
            f"unsupported octree class '{tree_id}' for full data; supported: {', '.join(sorted(FULL_PAYLOAD_BYTES))}")
    if not body:
        return 0
    payload = FULL_PAYLOAD_BYTES[tree_id]
    record = payload + 1
    nodes, pending, pos = 0, 1, 0
    size = len(body)
    while pending:
        if pos + record > size:
            raise OctreeFormatError(f"full tree body truncated at byte {size} ({pending} node records missing)")
        pending += _POPCOUNT[body[pos + payload]] - 1
        nodes += 1
        pos += record
    if pos != size:
        raise OctreeFormatError(f"{size - pos} trailing bytes after a full tree body of {pos} bytes")
    return nodes


def count_nodes(body: bytes, binary: bool, tree_id: str) -> int:
    """Node count of a body of either kind; see count_binary_nodes / count_full_nodes."""
    return count_binary_nodes(body) if binary else count_full_nodes(body, tree_id)
