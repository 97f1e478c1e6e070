"""The driver node, run with no OpenNI2 device attached (as in CI), exits non-zero with a clear
message, without needing a ROS master."""
import os
import subprocess

NODE = "openni2_camera_lite_node"


def _find_node():
    """The built node from the sourced workspace (devel/ or install/ on CMAKE_PREFIX_PATH)."""
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        path = os.path.join(prefix, "lib", "openni2_camera_lite", NODE)
        if prefix and os.access(path, os.X_OK):
            return path
    raise AssertionError(f"{NODE} not found on CMAKE_PREFIX_PATH: build the workspace and "
                         "source devel/setup.bash first")


def test_no_device_gives_a_clear_error_and_exit_status_1():
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:1")   # nothing listens there
    result = subprocess.run([_find_node()], env=env, capture_output=True, text=True, timeout=30)
    output = result.stdout + result.stderr
    assert result.returncode == 1, output
    assert "no OpenNI2 device found" in output
    assert "plugged in" in output
