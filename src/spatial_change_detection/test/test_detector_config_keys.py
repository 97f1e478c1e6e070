"""config/detector.yaml lists exactly the parameters detector_node reads, under the same names."""
import os
import re

import yaml
from spatial_change_detection.cfg import DetectorConfig

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))


def node_param_names():
    """Rosparams read in ros_params.cpp (pnh.param) plus the dynamic_reconfigure entries."""
    with open(os.path.join(HERE, "..", "src", "node", "ros_params.cpp")) as f:
        static = set(re.findall(r'pnh\.(?:param|getParam)\("(\w+)"', f.read()))
    dynamic = {p["name"] for p in DetectorConfig.config_description["parameters"]}
    return static, dynamic


def test_detector_yaml_keys_match_the_node_params():
    with open(os.path.join(ROOT, "config", "detector.yaml")) as f:
        keys = set(yaml.safe_load(f))
    static, dynamic = node_param_names()
    assert static, "no rosparams found in ros_params.cpp"
    assert keys == static | dynamic


def test_detector_yaml_defaults_match_the_cfg_defaults():
    with open(os.path.join(ROOT, "config", "detector.yaml")) as f:
        values = yaml.safe_load(f)
    for param in DetectorConfig.config_description["parameters"]:
        assert values[param["name"]] == param["default"], param["name"]


def test_detector_spec_yaml_sets_the_spec_values_of_node_params():
    """config/detector_spec.yaml (detect.launch semantics:=spec) = DetectionConfig::spec()."""
    with open(os.path.join(ROOT, "config", "detector_spec.yaml")) as f:
        values = yaml.safe_load(f)
    static, dynamic = node_param_names()
    assert set(values) <= static | dynamic
    assert values == {"exceeding_ratio": 0.0, "missing_ratio": 0.0, "tolerance_m": 0.0, "free_max_probability": 1.0,
                      "occupied_min_probability": 0.0, "volume_threshold_m3": 0.001,
                      "min_extent_m": 0.0, "min_width_m": 0.0, "min_cells": 0,
                      "extent_center": False, "registration_max_shift_m": 0.0,
                      "exceeding_firm_free_min_fraction": 0.0, "extent_growth_max_m": 0.0, "unseen_growth_m": 0.0}
