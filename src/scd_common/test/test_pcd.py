"""scd_common.pcd: the writer, the three DATA modes PCL writes, and clear errors for bad files."""
import os
import struct

import numpy as np
import pytest

from scd_common.pcd import PcdError, lzf_decompress, read_pcd_fields, read_pcd_xyz, write_pcd

HEADER = "VERSION 0.7\nFIELDS {f}\nSIZE {s}\nTYPE {t}\nCOUNT {c}\nWIDTH {w}\nHEIGHT {h}\nPOINTS {n}\nDATA {d}\n"


def _lzf_literals(raw):
    """A valid LZF stream of literal runs only (what liblzf emits for incompressible data)."""
    out = bytearray()
    for i in range(0, len(raw), 32):
        chunk = raw[i:i + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


@pytest.mark.parametrize("binary", [True, False])
def test_round_trip(tmp_path, binary):
    points = np.random.default_rng(0).uniform(-5, 5, (100, 3)).astype(np.float32)
    path = str(tmp_path / "c.pcd")
    write_pcd(path, points, binary=binary)
    assert np.allclose(read_pcd_xyz(path), points, atol=1e-4)
    fields, width, height = read_pcd_fields(path)
    assert (width, height) == (100, 1) and sorted(fields) == ["x", "y", "z"]
    assert open(path, "rb").read(200).count(b"FIELDS x y z") == 1


def test_writer_refuses_wrong_shape(tmp_path):
    with pytest.raises(PcdError, match=r"\(N, 3\)"):
        write_pcd(str(tmp_path / "c.pcd"), np.zeros((4, 2)))


def test_failed_write_keeps_the_previous_cloud(tmp_path, monkeypatch):
    path = str(tmp_path / "merged.pcd")
    write_pcd(path, np.ones((3, 3)))

    def disk_full(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", disk_full)
    with pytest.raises(OSError):
        write_pcd(path, np.zeros((1000, 3)), binary=False)
    monkeypatch.undo()
    assert np.array_equal(read_pcd_xyz(path), np.ones((3, 3), np.float32))
    assert os.listdir(tmp_path) == ["merged.pcd"]


def test_ascii_with_extra_fields_counts_and_padding(tmp_path):
    path = tmp_path / "rgb.pcd"
    path.write_text(HEADER.format(f="x y z _ normal rgb", s="4 4 4 1 4 4", t="F F F U F F", c="1 1 1 1 3 1",
                                  w=2, h=1, n=2, d="ascii") + "1 2 3 0 0 0 1 4.2e6\n5 6 7 0 1 0 0 0\n")
    fields, _, _ = read_pcd_fields(str(path))
    assert sorted(fields) == ["normal", "rgb", "x", "y", "z"]
    assert fields["normal"].shape == (2, 3) and fields["normal"][1].tolist() == [1, 0, 0]
    assert np.allclose(read_pcd_xyz(str(path)), [[1, 2, 3], [5, 6, 7]])


def test_binary_organised_cloud_keeps_nan_and_shape(tmp_path):
    rec = np.zeros(4, dtype=[("label", "<u4"), ("x", "<f4"), ("y", "<f4"), ("z", "<f4")])
    rec["label"], rec["x"], rec["z"] = [0, 11, 12, 0], [np.nan, 1, 2, np.nan], [0.5, 0.6, 0.7, 0.8]
    path = tmp_path / "org.pcd"
    path.write_bytes(HEADER.format(f="label x y z", s="4 4 4 4", t="U F F F", c="1 1 1 1", w=2, h=2, n=4,
                                   d="binary").encode() + rec.tobytes())
    fields, width, height = read_pcd_fields(str(path))
    assert (width, height) == (2, 2) and fields["label"].tolist() == [0, 11, 12, 0]
    assert np.isnan(fields["x"][0]) and fields["x"][1] == 1.0


def test_binary_compressed_is_column_major(tmp_path):
    n = 5
    x, y, z = (np.arange(n, dtype="<f4") + k for k in (0, 10, 20))
    label = np.arange(n, dtype="<u4")
    raw = b"".join(a.tobytes() for a in (x, y, z, label))
    comp = _lzf_literals(raw)
    path = tmp_path / "c.pcd"
    path.write_bytes(HEADER.format(f="x y z label", s="4 4 4 4", t="F F F U", c="1 1 1 1", w=n, h=1, n=n,
                                   d="binary_compressed").encode() + struct.pack("<II", len(comp), len(raw)) + comp)
    fields, _, _ = read_pcd_fields(str(path))
    assert fields["y"].tolist() == [10, 11, 12, 13, 14] and fields["label"].tolist() == [0, 1, 2, 3, 4]
    assert read_pcd_xyz(str(path))[2].tolist() == [2, 12, 22]


def test_lzf_literal_run_and_back_references():
    assert lzf_decompress(bytes([2]) + b"abc" + bytes([0x20, 2]), 6) == b"abcabc"
    # An overlapping reference repeats the last byte: 'a' then 5 copies.
    assert lzf_decompress(bytes([0]) + b"a" + bytes([0x60, 0]), 6) == b"aaaaaa"
    with pytest.raises(PcdError, match="back reference"):
        lzf_decompress(bytes([0x20, 5]), 3)
    with pytest.raises(PcdError, match="expected 9"):
        lzf_decompress(bytes([2]) + b"abc", 9)


@pytest.mark.parametrize("text,message", [
    (HEADER.format(f="x y z", s="4 4 4", t="F F F", c="1 1 1", w=2, h=1, n=2, d="binary") + "\x00" * 12,
     "truncated"),
    (HEADER.format(f="x y z", s="4 4 4", t="F F F", c="1 1 1", w=1, h=1, n=1, d="binary_compressed") + "\x00",
     "size header"),
    (HEADER.format(f="x y z", s="4 4 4", t="F F F", c="1 1 1", w=1, h=1, n=1, d="lzma"), "not supported"),
    (HEADER.format(f="a b c", s="4 4 4", t="F F F", c="1 1 1", w=1, h=1, n=1, d="ascii") + "1 2 3\n", "no x y z"),
    (HEADER.format(f="x y z", s="4 4 2", t="F F F", c="1 1 1", w=1, h=1, n=1, d="ascii") + "1 2 3\n",
     "unsupported field type F2"),
    (HEADER.format(f="x y z", s="4 4 4", t="F F F", c="1 1 1", w=2, h=1, n=2, d="ascii") + "1 2 3\n", "table is"),
    (HEADER.format(f="x y z", s="4 4", t="F F F", c="1 1 1", w=1, h=1, n=1, d="ascii"), "disagree"),
    ("VERSION 0.7\nFIELDS x y z\n", "before a DATA line"),
])
def test_malformed_files_are_refused_with_the_reason(tmp_path, text, message):
    path = tmp_path / "bad.pcd"
    path.write_bytes(text.encode("latin-1"))
    with pytest.raises(PcdError, match=message):
        read_pcd_fields(str(path))
    assert str(path) in str(pytest.raises(PcdError, read_pcd_xyz, str(path)).value)

