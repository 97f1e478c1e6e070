"""make_scenario's progress in a log (stderr not a terminal): status lines, no carriage returns
(issue 12: tqdm's redraws flooded roslaunch and CI logs)."""
import os
import subprocess

SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "config", "scenes",
                     "one_rack.yaml")


def test_progress_into_a_pipe_is_plain_lines(tmp_path):
    r = subprocess.run(["rosrun", "scenario_sim", "make_scenario", SCENE, "--frames", "3",
                        "--out", str(tmp_path / "x.bag")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "\r" not in r.stderr
    assert "x.bag: 100 % (3/3 frame" in r.stderr
