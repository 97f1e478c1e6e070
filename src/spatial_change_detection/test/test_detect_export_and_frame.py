"""`detect --export` (cells as PLY/PCD) and the frame the report takes from its inputs."""
import json
import os
import sys

import numpy as np
import pytest
from scd_common.pcd import read_pcd_fields, read_pcd_xyz

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_detect_cli import moved_box, run, scene  # noqa: E402,F401  (moved_box is a fixture)


def ascii_table(path, end_marker):
    """Header lines and the numeric rows after end_marker."""
    lines = open(path).read().splitlines()
    end = lines.index(end_marker)
    return lines[:end + 1], np.loadtxt(lines[end + 1:], ndmin=2)


def detect_with_exports(tmp_path, moved_box, *extra):
    out, ply, pcd = tmp_path / "out.json", tmp_path / "cells.ply", tmp_path / "cells.pcd"
    result = run("--model", moved_box[0], "--target", moved_box[1], "--export", ply, "--export", pcd,
                 "--json", out, *extra)
    assert result.returncode == 0, result.stderr
    return json.loads(out.read_text()), str(ply), str(pcd)


def test_pcd_holds_every_cell_with_kind_colour_and_cluster(tmp_path, moved_box):
    report, _, pcd = detect_with_exports(tmp_path, moved_box)
    fields, width, height = read_pcd_fields(pcd)  # the workspace's own reader
    assert list(fields) == ["x", "y", "z", "rgb", "kind", "cluster", "size_m"]
    assert fields["rgb"].dtype == np.uint32 and fields["kind"].dtype == np.uint8
    xyz = read_pcd_xyz(pcd)
    assert xyz.shape == (width * height, 3) and width > 0
    clusters = report["clusters"]
    assert set(fields["cluster"]) == set(range(len(clusters)))
    for point, rgb, kind, index in zip(xyz, fields["rgb"], fields["kind"], fields["cluster"]):
        cluster = clusters[index]
        assert kind == (0 if cluster["kind"] == "exceeding" else 1)
        assert rgb == (0xFF0000 if kind == 0 else 0x0000FF)
        assert np.all(point > cluster["min"]) and np.all(point < cluster["max"])
    for i, cluster in enumerate(clusters):
        sizes = fields["size_m"][fields["cluster"] == i].astype(float)
        assert np.sum(sizes ** 3) == pytest.approx(cluster["volume"], rel=1e-5)


def test_ply_header_announces_its_vertices_and_matches_the_pcd(tmp_path, moved_box):
    _, ply, pcd = detect_with_exports(tmp_path, moved_box)
    header, rows = ascii_table(ply, "end_header")
    assert header[:2] == ["ply", "format ascii 1.0"]
    assert "element vertex %d" % rows.shape[0] in header
    properties = [line.split()[-1] for line in header if line.startswith("property")]
    assert properties == ["x", "y", "z", "red", "green", "blue", "kind", "cluster", "size_m"]
    _, pcd_rows = ascii_table(pcd, "DATA ascii")
    assert np.allclose(rows[:, :3], pcd_rows[:, :3]) and np.array_equal(rows[:, 7], pcd_rows[:, 5])


def test_no_inconsistency_exports_empty_files(tmp_path, moved_box):
    _, ply, pcd = detect_with_exports(tmp_path, (moved_box[0], moved_box[0]))
    assert "element vertex 0" in open(ply).read()
    assert read_pcd_xyz(pcd).shape == (0, 3)


def test_export_refuses_other_extensions(tmp_path, moved_box):
    result = run("--model", moved_box[0], "--target", moved_box[1], "--export", tmp_path / "x.xyz",
                 "--json", tmp_path / "out.json")
    assert result.returncode == 2 and ".ply or .pcd" in result.stderr


def frame_of(tmp_path, moved_box, *extra):
    out = tmp_path / "frame.json"
    result = run("--model", moved_box[0], "--target", moved_box[1], "--json", out, *extra)
    return result, (json.loads(out.read_text())["frame_id"] if result.returncode == 0 else None)


def test_frame_comes_from_the_searchable_file_or_the_flag(tmp_path, moved_box):
    in_map = tmp_path / "map.yaml"
    in_map.write_text("frame_id: map\nmin: [0, 0, 0]\nmax: [2, 2, 2]\n")
    no_frame = tmp_path / "none.yaml"
    no_frame.write_text("min: [0, 0, 0]\nmax: [2, 2, 2]\n")
    assert frame_of(tmp_path, moved_box)[1] == "world"
    assert frame_of(tmp_path, moved_box, "--searchable", in_map)[1] == "map"
    assert frame_of(tmp_path, moved_box, "--frame", "odom")[1] == "odom"
    assert frame_of(tmp_path, moved_box, "--frame", "map", "--searchable", in_map)[1] == "map"
    assert frame_of(tmp_path, moved_box, "--frame", "map", "--searchable", no_frame)[1] == "map"
    result, _ = frame_of(tmp_path, moved_box, "--frame", "world", "--searchable", in_map)
    assert result.returncode == 1 and "frame mismatch" in result.stderr and "'map'" in result.stderr


def test_regions_mode_takes_the_regions_frame_and_refuses_a_searchable_box_elsewhere(tmp_path):
    target = scene(tmp_path / "target.bt", [((0.5, 0.5, 0.5), (0.7, 0.7, 0.7))])
    regions = tmp_path / "regions.yaml"
    regions.write_text("frame_id: map\nregions:\n"
                       "  shelf: {name: shelf, center: [0.5, 0.5, 0.5], size: [0.6, 0.6, 0.6], state: free}\n")
    searchable = tmp_path / "searchable.yaml"
    searchable.write_text("frame_id: world\nmin: [0, 0, 0]\nmax: [2, 2, 2]\n")
    out = tmp_path / "out.json"
    assert run("--regions", regions, "--target", target, "--json", out).returncode == 0
    assert json.loads(out.read_text())["frame_id"] == "map"
    result = run("--regions", regions, "--target", target, "--searchable", searchable, "--json", out)
    assert result.returncode == 1 and "frame mismatch" in result.stderr
