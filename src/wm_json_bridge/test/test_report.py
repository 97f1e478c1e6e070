"""Offline bridge on the detector's `detect --json` reports."""

import json

import pytest

from wm_json_bridge.cli import report_main
from wm_json_bridge.journal import read_journal
from wm_json_bridge.report import cycle_from_report


def report(clusters, mode="regions"):
    return {
        "format": "spatial_change_detection/detect/1",
        "mode": mode,
        "model": None,
        "target": "t.bt",
        "regions": "regions.yaml",
        "searchable": None,
        "frame_id": "world",
        "resolution": 0.02,
        "algorithm": "fast",
        "exceeding_ratio": 0,
        "missing_ratio": 0,
        "volume_threshold": 0.001,
        "counts": {},
        "clusters": clusters,
    }


MISSING_B3 = {
    "kind": "missing",
    "center": [0.0, -0.37, 0.95],
    "volume": 0.0149,
    "min": [-0.18, -0.5, 0.87],
    "max": [0.18, -0.24, 1.03],
    "cells": 30,
    "region_id": "box_b3",
    "region_name": "box box_b3 on rack rack_r1 level 1",
}
# More than moved_max_distance_m from box_b3, so not a "moved" pair.
NEW_ON_R2 = {
    "kind": "exceeding",
    "center": [2.2, -0.3, 0.45],
    "volume": 0.002,
    "min": [2.07, -0.45, 0.37],
    "max": [2.33, -0.2, 0.56],
    "cells": 250,
    "region_id": "rack_r2_l0_free_1",
    "region_name": "free space",
}


def test_report_becomes_a_cycle():
    c = cycle_from_report(report([MISSING_B3]), stamp_s=3.0)
    assert (c.mode, c.frame_id, c.model_id, c.target_id, c.stamp_s) == (
        "regions",
        "world",
        "regions.yaml",
        "t.bt",
        3.0,
    )
    assert c.detections[0].region_id == "box_b3" and c.detections[0].cell_count == 30


@pytest.mark.parametrize("bad", [{"format": "other"}, dict(report([]), clusters=[{"kind": "x"}])])
def test_bad_reports_raise(bad):
    with pytest.raises(ValueError):
        cycle_from_report(bad)


def test_cli_names_the_objects_and_journals_them(tmp_path, example_path, capsys):
    r1 = tmp_path / "r1.json"
    r1.write_text(json.dumps(report([MISSING_B3, NEW_ON_R2])))
    journal = tmp_path / "j.jsonl"
    assert report_main([str(r1), str(r1), "--model", example_path, "--journal", str(journal)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out == [
        "#1 object box_b3 missing (box on rack rack_r1 level 1)",
        "#2 unknown object at (2.20, -0.30, 0.45) m on rack rack_r2 level 0",
    ]  # the second, identical report is deduplicated
    assert len(read_journal(str(journal)).records) == 2


def test_cli_rejects_a_broken_report(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    assert report_main([str(bad), "--journal", str(tmp_path / "j.jsonl")]) == 1
    assert "not valid JSON" in capsys.readouterr().err
