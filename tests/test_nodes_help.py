"""Every node answers --help at once, with no ROS master running (rospy.init_node and the first
roscpp NodeHandle would otherwise wait for one forever), and names where its parameters are."""
import os
import socket
import subprocess

import pytest

NODES = [
    ("spatial_change_detection", "detector_node"),
    ("spatial_change_detection", "octree_builder_node"),
    ("wm_json_bridge", "wm_json_bridge_node"),
    ("region_definition_tool", "region_tool"),
    ("region_definition_tool", "searchable_space_tool"),
    ("octomap_file_tools", "file2octomap_msg"),
    ("octomap_file_tools", "octomap_msg2file"),
    ("camera_calibration_3pt", "phase1_record_tool_points"),
    ("camera_calibration_3pt", "phase2_click_camera_points"),
    ("camera_calibration_3pt", "publish_calibration"),
    ("camera_calibration_3pt", "tf_filter_relay"),
]


def unused_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("package,node", NODES)
def test_help_without_a_master_prints_the_usage_and_exits_0(package, node):
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{unused_port()}")
    r = subprocess.run(["rosrun", package, node, "--help"], capture_output=True, text=True,
                       timeout=20, env=env, stdin=subprocess.DEVNULL)
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"usage: rosrun {package} {node}" in r.stdout
    assert "README.md" in r.stdout
