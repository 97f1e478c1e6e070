"""Minimal PCD v0.7 reader (numpy): ascii, binary and binary_compressed (LZF) files (writing: region_definition_tool.pcd).

Enough for the prototype's inputs (merged simulated clouds) and the mOSD captures (organised,
binary_compressed, fields label x y z rgba). Invalid points stay NaN.
"""
import struct

import numpy as np

_TYPES = {("F", 4): "<f4", ("F", 8): "<f8", ("U", 1): "u1", ("U", 2): "<u2", ("U", 4): "<u4",
          ("I", 1): "i1", ("I", 2): "<i2", ("I", 4): "<i4"}


class PcdError(ValueError):
    """A PCD file this reader does not understand."""


def lzf_decompress(data, out_len):
    """Decompress an LZF block (liblzf format) to exactly out_len bytes."""
    out = bytearray(out_len)
    i = o = 0
    n = len(data)
    while i < n:
        ctrl = data[i]
        i += 1
        if ctrl < 32:   # literal run of ctrl + 1 bytes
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
        if ref + length <= o:   # no overlap: one slice copy
            out[o:o + length] = out[ref:ref + length]
        else:                   # overlapping run: byte by byte, as the format defines
            for k in range(length):
                out[o + k] = out[ref + k]
        o += length
    if o != out_len:
        raise PcdError(f"LZF data decompressed to {o} bytes, expected {out_len}")
    return bytes(out)


def _header(f):
    header = {}
    while True:
        line = f.readline()
        if not line:
            raise PcdError("PCD header ends before DATA")
        line = line.decode("ascii", "replace").strip()
        if not line or line.startswith("#"):
            continue
        key, _, value = line.partition(" ")
        header[key.upper()] = value.split()
        if key.upper() == "DATA":
            return header


def read_pcd(path):
    """(fields dict name -> array (N,), width, height) of a PCD file. Raises PcdError."""
    with open(path, "rb") as f:
        h = _header(f)
        body = f.read()
    names, sizes, types = h["FIELDS"], [int(s) for s in h["SIZE"]], h["TYPE"]
    counts = [int(c) for c in h.get("COUNT", ["1"] * len(names))]
    if any(c != 1 for c in counts):
        raise PcdError(f"{path}: fields with COUNT > 1 are not supported")
    width, height = int(h["WIDTH"][0]), int(h.get("HEIGHT", ["1"])[0])
    n = int(h.get("POINTS", [width * height])[0])
    try:
        dtypes = [np.dtype(_TYPES[(t, s)]) for t, s in zip(types, sizes)]
    except KeyError as e:
        raise PcdError(f"{path}: unsupported field type {e}") from e
    mode = h["DATA"][0]
    if mode == "ascii":
        table = np.loadtxt(body.decode().splitlines(), ndmin=2)
        fields = {nm: table[:, k].astype(dt) for k, (nm, dt) in enumerate(zip(names, dtypes))}
    elif mode == "binary":
        rec = np.dtype([(nm, dt) for nm, dt in zip(names, dtypes)])
        arr = np.frombuffer(body[:n * rec.itemsize], dtype=rec)
        fields = {nm: arr[nm].copy() for nm in names}
    elif mode == "binary_compressed":
        comp, raw = struct.unpack("<II", body[:8])
        data = lzf_decompress(body[8:8 + comp], raw)
        fields, offset = {}, 0
        for nm, dt in zip(names, dtypes):   # column-major: all of field 1, then field 2, ...
            fields[nm] = np.frombuffer(data, dtype=dt, count=n, offset=offset).copy()
            offset += n * dt.itemsize
    else:
        raise PcdError(f"{path}: unknown DATA mode {mode!r}")
    return fields, width, height
