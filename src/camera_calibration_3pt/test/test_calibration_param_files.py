"""The documented parameter files list exactly the fields of the node Config dataclasses."""
import dataclasses
import os

import yaml

from camera_calibration_3pt.phase1_node import Phase1Config
from camera_calibration_3pt.phase2_node import Phase2Config

CONFIG_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config")


def _keys(name):
    with open(os.path.join(CONFIG_DIR, name)) as f:
        return set(yaml.safe_load(f))


def test_phase_param_files_match_configs():
    assert _keys("phase1.yaml") == {f.name for f in dataclasses.fields(Phase1Config)}
    assert _keys("phase2.yaml") == {f.name for f in dataclasses.fields(Phase2Config)}


def test_phase_param_file_defaults_are_the_config_defaults():
    with open(os.path.join(CONFIG_DIR, "phase1.yaml")) as f:
        assert yaml.safe_load(f) == dataclasses.asdict(Phase1Config())
    with open(os.path.join(CONFIG_DIR, "phase2.yaml")) as f:
        assert yaml.safe_load(f) == dataclasses.asdict(Phase2Config())
