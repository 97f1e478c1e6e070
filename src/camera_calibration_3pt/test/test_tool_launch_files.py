"""The top-level setup launch files parse for every mode and name nodes that exist.

(roslaunch-check cannot be used: it needs the launch file to live inside a package.)
"""
import os

import pytest
import roslaunch.config
import roslib.packages

LAUNCH_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "launch")

CASES = [
    ("calibrate.launch", "phase:=1", {"phase1"}),
    ("calibrate.launch", "phase:=2", {"phase2", "rviz"}),
    ("calibrate.launch", "phase:=3", {"phase3", "publish_calibration"}),
    ("calibrate.launch", "phase:=publish", {"publish_calibration"}),
    ("verify_calibration.launch", "", {"publish_calibration", "verify_points_xyz", "rviz"}),
    ("verify_calibration.launch", "bag:=/tmp/x.bag rviz:=false",
     {"publish_calibration", "player", "tf_filter_relay", "verify_points_xyz"}),
    ("region_definition.launch", "", {"region_tool", "rviz"}),
    ("region_definition.launch", "tool:=both bag:=/tmp/x.bag",
     {"region_tool", "searchable_space_tool", "merge_clouds", "rviz"}),
    ("region_definition.launch", "tool:=searchable backdrop_pcd:=/tmp/x.pcd rviz:=false",
     {"searchable_space_tool", "merge_clouds"}),
]


@pytest.mark.parametrize("launch,args,expected", CASES)
def test_launch_file_starts_the_right_existing_nodes(launch, args, expected):
    path = os.path.join(LAUNCH_DIR, launch)
    config = roslaunch.config.load_config_default([(path, args.split())], None, verbose=False)
    names = {node.name for node in config.nodes}
    assert names == expected
    for node in config.nodes:
        assert roslib.packages.find_node(node.package, node.type), f"{node.package}/{node.type} not found"


def test_rviz_configs_named_by_the_launch_files_exist():
    config_dir = os.path.join(LAUNCH_DIR, "..", "config")
    for name in ("region_tool", "searchable_space_tool", "calibration_tool", "verify_calibration"):
        assert os.path.exists(os.path.join(config_dir, f"{name}.rviz")), name
