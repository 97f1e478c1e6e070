"""Reading the tools' outputs and the small file formats the bench handles itself."""
import json

import numpy as np
import pytest

from scd_eval.cache import Cache, key_of
from scd_common.pcd import lzf_decompress, read_pcd_fields, write_pcd
from scd_eval.reports_in import OutputError, load_detections, load_prototype, octree_resolution


def test_detect_report_clusters_become_detections(tmp_path):
    doc = {"format": "spatial_change_detection/detect/1", "clusters": [
        {"kind": "exceeding", "center": [1, 2, 3], "volume": 0.002, "min": [0.9, 1.9, 2.9],
         "max": [1.1, 2.1, 3.1], "cells": 16, "region_id": "", "region_name": ""},
        {"kind": "missing", "center": [0, 0, 0], "volume": 0.001, "min": [-1, -1, -1],
         "max": [1, 1, 1], "cells": 8, "region_id": "", "region_name": ""}]}
    path = tmp_path / "r.json"
    path.write_text(json.dumps(doc))
    dets = load_detections(str(path))
    assert [d.kind for d in dets] == ["exceeding", "missing"]
    assert dets[0].center == (1.0, 2.0, 3.0) and dets[0].cell_count == 16
    assert dets[1].volume_m3 == pytest.approx(0.001)


def test_malformed_detect_report_names_the_entry(tmp_path):
    path = tmp_path / "r.json"
    path.write_text(json.dumps({"clusters": [{"kind": "exceeding", "center": [1, 2]}]}))
    with pytest.raises(OutputError, match=r"clusters\[0\]"):
        load_detections(str(path))
    path.write_text(json.dumps({"nothing": 1}))
    with pytest.raises(OutputError, match="clusters"):
        load_detections(str(path))


def test_prototype_clusters_are_exceeding(tmp_path):
    path = tmp_path / "s.json"
    path.write_text(json.dumps({"clusters": [{"kind": "exceeding", "points": 1200,
                                              "center": [1, 1, 1], "min": [0, 0, 0],
                                              "max": [2, 2, 2], "box_volume_m3": 8.0}]}))
    (d,) = load_prototype(str(path))
    assert d.kind == "exceeding" and d.volume_m3 == 8.0 and d.cell_count == 1200


def test_octree_resolution_from_the_header(tmp_path):
    path = tmp_path / "m.ot"
    path.write_bytes(b"# Octomap OcTree file\nid OcTree\nsize 1\nres 0.05\ndata\n\x00\x01")
    assert octree_resolution(str(path)) == pytest.approx(0.05)
    path.write_bytes(b"# Octomap OcTree file\nid OcTree\ndata\n")
    with pytest.raises(OutputError):
        octree_resolution(str(path))


def test_lzf_literal_run_and_back_reference():
    assert lzf_decompress(bytes([2]) + b"abc" + bytes([0x20, 2]), 6) == b"abcabc"
    # An overlapping reference repeats the last byte: 'a' then 5 copies.
    assert lzf_decompress(bytes([0]) + b"a" + bytes([0x60, 0]), 6) == b"aaaaaa"


def test_pcd_write_then_read_roundtrip(tmp_path):
    pts = np.array([[0.0, 1.0, 2.0], [3.5, -1.25, 0.5]])
    write_pcd(str(tmp_path / "c.pcd"), pts)
    fields, width, height = read_pcd_fields(str(tmp_path / "c.pcd"))
    assert (width, height) == (2, 1)
    np.testing.assert_allclose(np.column_stack([fields["x"], fields["y"], fields["z"]]), pts)


def test_cache_entry_appears_only_when_complete(tmp_path):
    cache = Cache(str(tmp_path))
    key = key_of(step="x", args=[1])
    with pytest.raises(RuntimeError):
        cache.produce("x", key, lambda d: (_ for _ in ()).throw(RuntimeError("boom")))
    assert cache.get("x", key) is None
    calls = []
    d = cache.produce("x", key, lambda d: calls.append(d))
    assert cache.produce("x", key, lambda d: calls.append(d)) == d
    assert len(calls) == 1
    assert key != key_of(step="x", args=[2])
