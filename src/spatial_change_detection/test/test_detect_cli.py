"""The offline `detect` CLI end to end: octree files in, the documented JSON out."""
import json
import os
import subprocess
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import octree_files  # noqa: E402

RES = 0.1
ROOM = ((0.0, 0.0, 0.0), (2.0, 2.0, 2.0))


def find_detect():
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        candidate = os.path.join(prefix, "lib", "scd_core", "detect")
        if prefix and os.access(candidate, os.X_OK):
            return candidate
    raise AssertionError("detect executable not found in CMAKE_PREFIX_PATH; build and source devel/setup.bash")


def scene(path, boxes, res=RES):
    voxels = octree_files.voxels_in_box(res, ROOM[0], ROOM[1], False, {})
    for lo, hi in boxes:
        octree_files.voxels_in_box(res, lo, hi, True, voxels)
    octree_files.write_tree(str(path), res, voxels)
    return str(path)


def run(*args):
    return subprocess.run([find_detect()] + [str(a) for a in args], capture_output=True, text=True, timeout=60)


@pytest.fixture
def moved_box(tmp_path):
    model = scene(tmp_path / "model.bt", [((0.2, 0.2, 0.2), (0.5, 0.5, 0.5))])
    target = scene(tmp_path / "target.ot", [((1.2, 0.2, 0.2), (1.5, 0.5, 0.5))])
    return model, target


@pytest.mark.parametrize("algorithm", ["fast", "thesis"])
def test_moved_box_gives_one_exceeding_and_one_missing_cluster(tmp_path, moved_box, algorithm):
    out = tmp_path / "out.json"
    result = run("--model", moved_box[0], "--target", moved_box[1], "--algorithm", algorithm, "--json", out)
    assert result.returncode == 0, result.stderr
    report = json.loads(out.read_text())
    assert report["mode"] == "octree" and report["algorithm"] == algorithm
    assert report["counts"] == {"exceeding": 1, "missing": 1}
    exceeding, missing = report["clusters"]
    assert exceeding["kind"] == "exceeding" and missing["kind"] == "missing"
    assert exceeding["center"] == pytest.approx([1.35, 0.35, 0.35])
    assert missing["center"] == pytest.approx([0.35, 0.35, 0.35])
    assert exceeding["volume"] == pytest.approx(0.027)
    assert exceeding["min"] == pytest.approx([1.2, 0.2, 0.2]) and exceeding["max"] == pytest.approx([1.5, 0.5, 0.5])
    assert exceeding["cells"] >= 1
    assert set(report["timing"]) >= {"load_s", "compare_s", "cluster_s", "total_s", "median_total_s",
                                     "median_cpu_s"}


def test_volume_threshold_and_searchable_box_apply(tmp_path, moved_box):
    out = tmp_path / "out.json"
    searchable = tmp_path / "searchable.yaml"
    searchable.write_text("frame_id: world\nmin: [1.0, 0, 0]\nmax: [2, 2, 2]\n")
    assert run("--model", moved_box[0], "--target", moved_box[1], "--searchable", searchable,
               "--json", out).returncode == 0
    assert [c["kind"] for c in json.loads(out.read_text())["clusters"]] == ["exceeding"]
    assert run("--model", moved_box[0], "--target", moved_box[1], "--volume-threshold", 0.03,
               "--json", out).returncode == 0
    assert json.loads(out.read_text())["clusters"] == []


def test_regions_mode_reports_intruded_free_and_emptied_occupied_region(tmp_path):
    target = scene(tmp_path / "target.bt", [((0.5, 0.5, 0.5), (0.7, 0.7, 0.7))])
    regions = tmp_path / "regions.yaml"
    regions.write_text(
        "frame_id: world\nregions:\n"
        "  shelf: {name: free shelf, center: [0.5, 0.5, 0.5], size: [0.6, 0.6, 0.6], state: free}\n"
        "  box_1: {name: box one, center: [1.5, 1.5, 0.15], size: [0.3, 0.3, 0.3], state: occupied}\n")
    out = tmp_path / "out.json"
    # --min-cells 0: the intruding box is 8 cells of 10 cm, under the default evidence threshold.
    result = run("--target", target, "--regions", regions, "--missing-ratio", 0.1, "--min-cells", 0,
                 "--json", out)
    assert result.returncode == 0, result.stderr
    report = json.loads(out.read_text())
    assert report["mode"] == "regions" and report["model"] is None
    assert [(c["kind"], c["region_id"]) for c in report["clusters"]] == [("exceeding", "shelf"), ("missing", "box_1")]
    assert report["clusters"][0]["volume"] == pytest.approx(0.008)
    assert report["clusters"][1]["region_name"] == "box one"


def test_bad_inputs_exit_with_a_message(tmp_path, moved_box):
    out = tmp_path / "out.json"
    coarse = scene(tmp_path / "coarse.bt", [], res=0.2)
    result = run("--model", moved_box[0], "--target", coarse, "--json", out)
    assert result.returncode == 1 and "resolution mismatch" in result.stderr
    garbage = tmp_path / "garbage.bt"
    garbage.write_bytes(b"# Octomap OcTree binary file\nid OcTree\nres 0.1\ndata\n" + b"\xff" * 100)
    result = run("--model", moved_box[0], "--target", garbage, "--json", out)
    assert result.returncode == 1 and "malformed" in result.stderr
    bad_regions = tmp_path / "bad.yaml"
    bad_regions.write_text("regions:\n  r: {center: [0, 0, 0], size: [0, 1, 1], state: free}\n")
    result = run("--target", moved_box[1], "--regions", bad_regions, "--json", out)
    assert result.returncode == 1 and "size must be finite and > 0" in result.stderr
    assert run("--model", moved_box[0], "--json", out).returncode == 2
    assert run("--model", moved_box[0], "--target", moved_box[1], "--json", out, "--exceeding-ratio", "x").returncode == 2


def test_tolerance_absorbs_a_one_voxel_shift_and_semantics_spec_restores_spec(tmp_path):
    model = scene(tmp_path / "model.bt", [((1.0, 0.2, 0.2), (1.1, 1.8, 1.8))])  # a wall
    target = scene(tmp_path / "target.bt", [((1.1, 0.2, 0.2), (1.2, 1.8, 1.8))])  # seen 0.1 m off
    out = tmp_path / "out.json"
    assert run("--model", model, "--target", target, "--tolerance", 0.1, "--json", out).returncode == 0
    report = json.loads(out.read_text())
    assert report["counts"] == {"exceeding": 0, "missing": 0}
    assert report["tolerance"] == pytest.approx(0.1)
    assert {"free_max_probability", "occupied_min_probability"} <= set(report)
    assert run("--model", model, "--target", target, "--semantics", "spec", "--json", out).returncode == 0
    report = json.loads(out.read_text())
    assert report["counts"] == {"exceeding": 1, "missing": 1}
    assert (report["tolerance"], report["free_max_probability"], report["occupied_min_probability"]) == (0, 1, 0)
    assert run("--model", model, "--target", target, "--semantics", "loose", "--json", out).returncode == 2


def test_center_flag_and_registration_report(tmp_path):
    # An L-shaped block: the cell mean and the middle of the bounds differ.
    model = scene(tmp_path / "model.ot", [])
    target = scene(tmp_path / "target.ot", [((0.5, 0.5, 1.0), (0.8, 0.6, 1.2)), ((0.5, 0.6, 1.1), (0.6, 0.9, 1.2))])
    out = tmp_path / "out.json"
    assert run("--model", model, "--target", target, "--min-cells", 0, "--json", out).returncode == 0
    report = json.loads(out.read_text())
    assert report["center_estimate"] == "extent" and report["registration_max_shift"] == 0
    assert report["registration"]["applied"] is False
    (cluster,) = report["clusters"]
    assert cluster["center"] == pytest.approx([(a + b) / 2 for a, b in zip(cluster["min"], cluster["max"])])
    assert run("--model", model, "--target", target, "--center", "cells", "--min-cells", 0, "--json", out).returncode == 0
    report = json.loads(out.read_text())
    assert report["center_estimate"] == "cells"
    assert report["clusters"][0]["center"] != pytest.approx(cluster["center"])
    assert run("--model", model, "--target", target, "--center", "middle", "--json", out).returncode == 2
    assert run("--model", model, "--target", target, "--registration-max-shift", 0.2, "--json", out).returncode == 0
    report = json.loads(out.read_text())
    assert report["registration_max_shift"] == pytest.approx(0.2)
    assert set(report["registration"]) >= {"applied", "translation", "rpy", "pairs", "rms_before", "note"}


def test_profile_flag_sets_the_fixed_camera_tolerance_and_unknown_profiles_are_refused(tmp_path, moved_box):
    out = tmp_path / "out.json"
    assert run("--model", moved_box[0], "--target", moved_box[1], "--json", out).returncode == 0
    report = json.loads(out.read_text())
    assert (report["tolerance"], report["min_extent"], report["min_cells"]) == (0.04, 0.05, 10)
    assert run("--model", moved_box[0], "--target", moved_box[1], "--profile", "fixed-camera",
               "--json", out).returncode == 0
    assert json.loads(out.read_text())["tolerance"] == 0
    assert run("--model", moved_box[0], "--target", moved_box[1], "--profile", "tabletop",
               "--json", out).returncode == 2
    assert run("--model", moved_box[0], "--target", moved_box[1], "--min-cells", "ten",
               "--json", out).returncode == 2


def test_compact_and_liboctomap_trees_give_the_same_report(tmp_path, moved_box):
    reports = {}
    for trees in ("compact", "octomap"):
        out = tmp_path / ("%s.json" % trees)
        result = run("--model", moved_box[0], "--target", moved_box[1], "--trees", trees,
                     "--viewpoint", "1.0,1.0,1.9", "--json", out)
        assert result.returncode == 0, result.stderr
        reports[trees] = json.loads(out.read_text())
    assert reports["compact"]["counts"] == {"exceeding": 1, "missing": 1}
    assert reports["compact"]["clusters"] == reports["octomap"]["clusters"]
    bad = run("--model", moved_box[0], "--target", moved_box[1], "--trees", "pointer", "--json", tmp_path / "x.json")
    assert bad.returncode == 2 and "--trees needs compact or octomap" in bad.stderr


# The detect JSON's name of each detector.yaml parameter both the CLI and the node take.
CLI_JSON_NAMES = {"exceeding_ratio": "exceeding_ratio", "missing_ratio": "missing_ratio",
                  "volume_threshold_m3": "volume_threshold", "min_extent_m": "min_extent",
                  "min_width_m": "min_width", "min_cells": "min_cells", "tolerance_m": "tolerance",
                  "free_max_probability": "free_max_probability",
                  "occupied_min_probability": "occupied_min_probability",
                  "registration_max_shift_m": "registration_max_shift",
                  "exceeding_firm_free_min_fraction": "exceeding_firm_free_min_fraction",
                  "model_firm_free_max_probability": "model_firm_free_max_probability",
                  "extent_growth_max_m": "extent_growth_max",
                  "unseen_growth_m": "unseen_growth"}


def yaml_values(*names):
    import yaml
    values = {}
    for name in names:
        with open(os.path.join(os.path.dirname(__file__), "..", "..", "..", "config", name)) as f:
            values.update(yaml.safe_load(f))
    return values


@pytest.mark.parametrize("profile,files", [("robot", ("detector.yaml",)),
                                           ("fixed-camera", ("detector.yaml", "detector_fixed_camera.yaml"))])
def test_cli_profiles_carry_the_node_yaml_defaults(tmp_path, moved_box, profile, files):
    out = tmp_path / "out.json"
    result = run("--model", moved_box[0], "--target", moved_box[1], "--profile", profile, "--json", out)
    assert result.returncode == 0, result.stderr
    report = json.loads(out.read_text())
    node = yaml_values(*files)
    for param, key in CLI_JSON_NAMES.items():
        assert report[key] == pytest.approx(node[param]), param
