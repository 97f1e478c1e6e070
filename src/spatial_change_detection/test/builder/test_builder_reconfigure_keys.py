"""cfg/OctreeBuilder.cfg carries exactly the sensor_model/* rosparams, with their defaults."""
import os
import re

import yaml
from spatial_change_detection.cfg import OctreeBuilderConfig

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", "..", ".."))
PARAMS = {p["name"]: p for p in OctreeBuilderConfig.config_description["parameters"]}


def test_cfg_names_are_the_sensor_model_params_the_node_reads():
    # The params are read in the ROS-free core (scd_core), the .cfg is the node package's.
    with open(os.path.join(ROOT, "src", "scd_core", "src", "builder", "builder_params.cpp")) as f:
        read = set(re.findall(r'"sensor_model/(\w+)"', f.read()))
    assert read, "no sensor_model params found in builder_params.cpp"
    assert set(PARAMS) == read


def test_builder_yaml_sensor_model_is_the_cfg_default_and_in_range():
    with open(os.path.join(ROOT, "config", "builder.yaml")) as f:
        model = yaml.safe_load(f)["sensor_model"]
    assert set(model) == set(PARAMS)
    for name, value in model.items():
        assert value == PARAMS[name]["default"], name
        assert PARAMS[name]["min"] <= value <= PARAMS[name]["max"], name


def test_cfg_descriptions_carry_units():
    for name, param in PARAMS.items():
        assert re.search(r"\[(m|probability)\]$", param["description"]), name
