"""The soak harness, run for 60 s as CI's short version of `make soak` (issue 12): the live chain
on a looping recording (bag loop wraps included) keeps every node up, integrates the clouds,
drops none at the wraps and leaves a journal with gap-free sequence numbers. RSS growth is
judged by the 10-minute runs of `make soak`, not here (one minute is mostly warm-up)."""
import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "bench", "soak"))

import proc_stats  # noqa: E402


def test_rss_and_cpu_of_this_process_are_read_from_proc():
    assert proc_stats.rss_mib(os.getpid()) > 1.0
    assert proc_stats.cpu_s(os.getpid()) > 0.0
    assert proc_stats.rss_mib(2 ** 22 + 7) is None   # above pid_max: no such process


def test_growth_is_the_slope_after_the_warmup():
    times = [0, 10, 20, 30, 40, 50, 60]
    rss = [10, 80, 100, 100.5, 101, 101.5, 102]      # a fill, then 0.5 MiB per 10 s
    assert proc_stats.growth_mib_per_min(times, rss, warmup_s=20) == pytest.approx(3.0)
    assert proc_stats.growth_mib_per_min(times[:2], rss[:2], warmup_s=0) is None


def test_a_one_minute_soak_keeps_the_chain_up_and_the_journal_whole(tmp_path):
    out = tmp_path / "soak"
    proc = subprocess.run(
        [sys.executable, os.path.join(ROOT, "bench", "soak", "soak.py"), "--duration-s", "60",
         "--sample-s", "10", "--warmup-s", "20", "--pass-s", "10", "--resolution", "qvga",
         "--rate-hz", "30", "--cache", str(tmp_path / "cache"), "--out", str(out)],
        capture_output=True, text=True, timeout=600)
    assert proc.returncode in (0, 1), proc.stdout[-3000:] + proc.stderr[-3000:]
    result = json.loads((tmp_path / "soak.json").read_text())["result"]
    assert result["crashed"] == [], result
    assert result["journal_error"] is None and result["journal_records"] > 0, result
    # 6 loop wraps in 60 s. At a wrap only the clouds still in flight from the pass that ended
    # may go (their tf is cleared with the jump back; one stamped after a new-pass cloud is a pose
    # jump): at most the builder's tf queue (5) per wrap. Runs here lost 0-4 in all. Issue 12 had
    # seen 107 lost at one wrap (the builder stuck on TF_OLD_DATA).
    wraps = 60 // 10
    assert result["clouds_dropped"] + result["clouds_refused"] <= 5 * wraps, result
    # Played at 30 Hz: the builder keeps up with QVGA (a shared CI machine: half is the floor).
    assert result["integration_rate_hz"] > 15.0, result
    assert result["detector_cycles"] > 10, result
    assert set(result["rss_end_mib"]) == {"/player", "/camera/camera_nodelet_manager",
                                          "/octree_builder", "/detector", "/wm_json_bridge"}
    assert (tmp_path / "soak.png").stat().st_size > 1000
    assert "gap-free" in (tmp_path / "soak.md").read_text()
