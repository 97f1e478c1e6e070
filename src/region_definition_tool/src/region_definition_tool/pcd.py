"""Minimal PCD (Point Cloud Data, v0.7) reader/writer for x y z clouds (ROS-free).

Writes ``FIELDS x y z`` float32 as ``ascii`` or ``binary``, which PCL, CloudCompare and
``pcl_viewer`` read. Reads ascii and binary files with any fields, returning x y z.
"""
import numpy as np

_TYPES = {("F", 4): "<f4", ("F", 8): "<f8", ("U", 1): "u1", ("U", 2): "<u2", ("U", 4): "<u4",
          ("I", 1): "i1", ("I", 2): "<i2", ("I", 4): "<i4", ("U", 8): "<u8", ("I", 8): "<i8"}


class PcdError(ValueError):
    """The PCD file is malformed or uses a feature this reader does not support."""


def write_pcd(path: str, points: np.ndarray, binary: bool = True) -> None:
    """Write an (N, 3) array of x y z [m] to ``path``.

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
    )
    with open(path, "wb") as stream:
        stream.write(header.encode("ascii"))
        if binary:
            stream.write(np.ascontiguousarray(points).tobytes())
        else:
            np.savetxt(stream, points, fmt="%.6g")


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


def read_pcd(path: str) -> np.ndarray:
    """Read the x y z [m] of a PCD file as an (N, 3) float32 array.

    Raises:
        PcdError: malformed header, unsupported encoding (binary_compressed) or truncated data.
        OSError: the file cannot be read.
    """
    with open(path, "rb") as stream:
        header = _parse_header(stream, path)
        dtype = _dtype(header, path)
        try:
            n = int(header.get("POINTS", [0])[0])
        except ValueError:
            raise PcdError(f"{path}: POINTS is not a number") from None
        encoding = header["DATA"][0].lower() if header["DATA"] else ""
        if encoding == "binary":
            raw = stream.read(n * dtype.itemsize)
            if len(raw) < n * dtype.itemsize:
                raise PcdError(f"{path}: truncated: {n} points announced, {len(raw) // dtype.itemsize} present")
            data = np.frombuffer(raw, dtype=dtype, count=n)
        elif encoding == "ascii":
            table = np.loadtxt(stream, ndmin=2) if n else np.zeros((0, len(dtype.names)))
            if table.shape[0] != n:
                raise PcdError(f"{path}: {n} points announced, {table.shape[0]} rows present")
            return _ascii_xyz(table, header)
        else:
            raise PcdError(f"{path}: DATA {encoding!r} not supported (use ascii or binary)")
    return np.stack([data["x"], data["y"], data["z"]], axis=1).astype(np.float32)


def _ascii_xyz(table, header):
    fields = header["FIELDS"]
    counts = [int(c) for c in header.get("COUNT", ["1"] * len(fields))]
    offsets = np.cumsum([0] + counts[:-1])
    cols = [offsets[fields.index(axis)] for axis in ("x", "y", "z")]
    return table[:, cols].astype(np.float32)
