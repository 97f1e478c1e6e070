"""Every launch file's args carry doc=, so `roslaunch --ros-args FILE` explains each one."""
import glob
import os
import subprocess
import xml.etree.ElementTree as ET

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LAUNCH_FILES = sorted(glob.glob(os.path.join(ROOT, "launch", "*.launch"))
                      + glob.glob(os.path.join(ROOT, "src", "*", "launch", "*.launch")))
IDS = [os.path.relpath(path, ROOT) for path in LAUNCH_FILES]


def declared_args(path):
    """<arg>s the file declares; those inside <include> only pass values to the included file."""
    def walk(element):
        for child in element:
            if child.tag == "arg":
                yield child
            elif child.tag != "include":
                yield from walk(child)
    return list(walk(ET.parse(path).getroot()))


def test_the_workspace_has_launch_files():
    assert len(LAUNCH_FILES) >= 9


@pytest.mark.parametrize("path", LAUNCH_FILES, ids=IDS)
def test_every_settable_arg_has_a_doc(path):
    # An arg with value= is a constant roslaunch does not let the user set; --ros-args still lists it
    # when the value is empty, which the roslaunch test below catches.
    missing = [arg.get("name") for arg in declared_args(path)
               if arg.get("value") is None and not (arg.get("doc") or "").strip()]
    assert not missing, "%s: <arg>s without doc=: %s" % (os.path.relpath(path, ROOT), ", ".join(missing))


@pytest.mark.parametrize("path", LAUNCH_FILES, ids=IDS)
def test_roslaunch_ros_args_lists_every_arg_documented(path):
    env = dict(os.environ, PATH="/usr/bin:" + os.environ.get("PATH", ""))
    result = subprocess.run(["roslaunch", "--ros-args", path], capture_output=True, text=True, timeout=60, env=env)
    assert result.returncode == 0, result.stdout + result.stderr
    listed = [line.strip() for line in result.stdout.splitlines() if line.startswith("  ")]
    assert listed, result.stdout
    undocumented = [line for line in listed if line.endswith(": undocumented")]
    assert not undocumented, "\n".join(undocumented)
