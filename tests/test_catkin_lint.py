"""Every package in src/ is catkin_lint clean at -W2 (REP-conformant manifests and CMakeLists)."""
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def test_all_packages_are_catkin_lint_clean_at_w2():
    # --offline: CI has no rosdep database (it needs the network); dependency names are then
    # checked against the installed packages only.
    result = subprocess.run(["catkin_lint", "-W2", "--offline", "--strict", os.path.join(ROOT, "src")],
                            capture_output=True, text=True, env=dict(os.environ, PATH="/usr/bin:" + os.environ["PATH"]))
    problems = [line for line in (result.stdout + result.stderr).splitlines()
                if ": error:" in line or ": warning:" in line or ": notice:" in line]
    assert result.returncode == 0 and not problems, "\n".join(problems) or result.stderr
