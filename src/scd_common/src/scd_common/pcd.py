"""PCD (Point Cloud Data v0.7) files: an x y z writer and a reader for any fields (numpy).

Writes ``FIELDS x y z`` float32 as ``ascii`` or ``binary`` (PCL, CloudCompare and ``pcl_viewer``
read them), atomically. Reads ``ascii``, ``binary`` and ``binary_compressed`` (LZF) files with
any fields, organised or not; invalid points stay NaN as PCL writes them.
"""
import struct

import numpy as np

from .atomic_io import write_atomic

_TYPES = {("F", 4): "<f4", ("F", 8): "<f8", ("U", 1): "u1", ("U", 2): "<u2", ("U", 4): "<u4",
          ("I", 1): "i1", ("I", 2): "<i2", ("I", 4): "<i4", ("U", 8): "<u8", ("I", 8): "<i8"}


class PcdError(ValueError):
    """The PCD file is malformed or uses a feature this reader does not support."""


def write_pcd(path: str, points: np.ndarray, binary: bool = True) -> None:
    """Write an (N, 3) array of x y z [m] to ``path`` (a reader sees the old file or the new one).

    Raises:
        PcdError: ``points`` is not (N, 3).
        OSError: the file cannot be written.
    """
    points = np.asarray(points, dtype="<f4")
    if points.ndim != 2 or points.shape[1] != 3:
        raise PcdError(f"points must have shape (N, 3), got {points.shape}")
    n = points.shape[0]
    header = (
        "# .PCD v0.7 - Point Cloud Data file format\n"
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
        f"WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\n"
        f"DATA {'binary' if binary else 'ascii'}\n"
    ).encode("ascii")
    if binary:
        body = np.ascontiguousarray(points).tobytes()
    else:
        body = "".join("%.6g %.6g %.6g\n" % tuple(p) for p in points.tolist()).encode("ascii")
    write_atomic(path, header + body)


def read_pcd_xyz(path: str) -> np.ndarray:
    """The x y z [m] of a PCD file as an (N, 3) float32 array.

    Raises:
        PcdError: malformed header or data, no x y z fields, unsupported field type.
        OSError: the file cannot be read.
    """
    fields, _, _ = read_pcd_fields(path)
    return np.stack([fields["x"], fields["y"], fields["z"]], axis=1).astype(np.float32)


def read_pcd_fields(path: str):
    """(fields, width, height) of a PCD file: fields maps each name to an (N,) array, or
    (N, COUNT) for a field with COUNT > 1; padding fields ``_`` are dropped.

    Raises:
        PcdError: malformed header or data, no x y z fields, unsupported field type or DATA mode.
        OSError: the file cannot be read.
    """
    with open(path, "rb") as stream:
        header = _parse_header(stream, path)
        body = stream.read()
    dtype = _dtype(header, path)
    try:
        width = int(header["WIDTH"][0])
        height = int(header.get("HEIGHT", ["1"])[0])
        n = int(header.get("POINTS", [width * height])[0])
    except (KeyError, IndexError, ValueError):
        raise PcdError(f"{path}: WIDTH/HEIGHT/POINTS missing or not numbers") from None
    mode = header["DATA"][0].lower() if header["DATA"] else ""
    if mode == "binary":
        records = _binary(body, dtype, n, path)
    elif mode == "ascii":
        records = _ascii(body, dtype, n, path)
    elif mode == "binary_compressed":
        records = _compressed(body, dtype, n, path)
    else:
        raise PcdError(f"{path}: DATA {mode!r} not supported (ascii, binary or binary_compressed)")
    return {name: records[name].copy() for name in dtype.names if not name.startswith("_pad")}, width, height


def lzf_decompress(data: bytes, out_len: int) -> bytes:
    """Decompress an LZF block (liblzf format) to exactly ``out_len`` bytes.

    Raises:
        PcdError: corrupt data, or a length other than ``out_len``.
    """
    out = bytearray(out_len)
    i = o = 0
    n = len(data)
    try:
        while i < n:
            ctrl = data[i]
            i += 1
            if ctrl < 32:  # literal run of ctrl + 1 bytes
                length = ctrl + 1
                out[o:o + length] = data[i:i + length]
                i += length
                o += length
                continue
            length = ctrl >> 5
            if length == 7:
                length += data[i]
                i += 1
            ref = o - ((ctrl & 0x1F) << 8) - data[i] - 1
            i += 1
            length += 2
            if ref < 0:
                raise PcdError("corrupt LZF data (back reference before start)")
            if ref + length <= o:  # no overlap: one slice copy
                out[o:o + length] = out[ref:ref + length]
            else:  # an overlapping run repeats bytes as it goes: byte by byte, as the format defines
                for k in range(length):
                    out[o + k] = out[ref + k]
            o += length
    except IndexError:
        raise PcdError("corrupt LZF data (ends inside a run)") from None
    if o != out_len:
        raise PcdError(f"LZF data decompressed to {o} bytes, expected {out_len}")
    return bytes(out)


def _parse_header(stream, path):
    header = {}
    while True:
        line = stream.readline()
        if not line:
            raise PcdError(f"{path}: header ended before a DATA line")
        text = line.decode("ascii", errors="replace").strip()
        if not text or text.startswith("#"):
            continue
        key, _, value = text.partition(" ")
        header[key.upper()] = value.split()
        if key.upper() == "DATA":
            return header


def _dtype(header, path):
    try:
        fields = header["FIELDS"]
        sizes = [int(s) for s in header["SIZE"]]
        types = header["TYPE"]
        counts = [int(c) for c in header.get("COUNT", ["1"] * len(fields))]
    except (KeyError, ValueError):
        raise PcdError(f"{path}: FIELDS/SIZE/TYPE/COUNT missing or malformed") from None
    if not (len(fields) == len(sizes) == len(types) == len(counts)):
        raise PcdError(f"{path}: FIELDS, SIZE, TYPE and COUNT disagree in length")
    if not {"x", "y", "z"} <= set(fields):
        raise PcdError(f"{path}: no x y z fields (fields: {fields})")
    parts = []
    for i, (name, size, typ, count) in enumerate(zip(fields, sizes, types, counts)):
        code = _TYPES.get((typ.upper(), size))
        if code is None:
            raise PcdError(f"{path}: unsupported field type {typ}{size} for {name}")
        parts.append((name if name != "_" else f"_pad{i}", code, (count,) if count > 1 else ()))
    return np.dtype(parts)


def _binary(body, dtype, n, path):
    if len(body) < n * dtype.itemsize:
        raise PcdError(f"{path}: truncated: {n} points announced, {len(body) // dtype.itemsize} present")
    return np.frombuffer(body, dtype=dtype, count=n)


def _ascii(body, dtype, n, path):
    columns = sum(int(np.prod(dtype[name].shape)) for name in dtype.names)
    try:
        table = np.loadtxt(body.decode("ascii").splitlines(), ndmin=2) if n else np.zeros((0, columns))
    except (UnicodeDecodeError, ValueError) as err:
        raise PcdError(f"{path}: ascii data is not a table of numbers: {err}") from None
    if table.shape != (n, columns):
        raise PcdError(f"{path}: {n} points of {columns} values announced, table is {table.shape}")
    records = np.zeros(n, dtype=dtype)
    col = 0
    for name in dtype.names:
        width = int(np.prod(dtype[name].shape))
        values = table[:, col:col + width]
        records[name] = values.reshape(records[name].shape)
        col += width
    return records


def _compressed(body, dtype, n, path):
    if len(body) < 8:
        raise PcdError(f"{path}: binary_compressed data lacks its size header")
    compressed_len, raw_len = struct.unpack("<II", body[:8])
    if raw_len != n * dtype.itemsize:
        raise PcdError(f"{path}: binary_compressed holds {raw_len} bytes, {n} points need {n * dtype.itemsize}")
    try:
        raw = lzf_decompress(body[8:8 + compressed_len], raw_len)
    except PcdError as err:
        raise PcdError(f"{path}: {err}") from None
    # Column-major: all points' values of the first field, then of the second, ...
    records = np.zeros(n, dtype=dtype)
    offset = 0
    for name in dtype.names:
        sub = dtype[name]
        records[name] = np.frombuffer(raw, dtype=sub.base, count=n * max(1, int(np.prod(sub.shape))),
                                      offset=offset).reshape(records[name].shape)
        offset += n * sub.itemsize
    return records
