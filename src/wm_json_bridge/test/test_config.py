"""BridgeConfig validation and the commented YAML that documents it."""

import os

import pytest
import yaml

from wm_json_bridge.config import BridgeConfig

YAML = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config", "wm_bridge.yaml")


def test_yaml_keys_match_the_config_fields():
    with open(YAML) as f:
        doc = yaml.safe_load(f)
    assert sorted(doc) == sorted(BridgeConfig.keys())


def test_yaml_values_are_the_defaults_and_valid():
    with open(YAML) as f:
        cfg = BridgeConfig.from_dict(yaml.safe_load(f))
    cfg.validate()
    assert cfg == BridgeConfig()


def test_every_yaml_parameter_has_a_comment():
    with open(YAML) as f:
        lines = [x for x in f if x.strip() and not x.startswith("#")]
    assert all("#" in x for x in lines)


@pytest.mark.parametrize(
    "bad, message",
    [
        ({"dedup_distance_m": -1.0}, "dedup_distance_m"),
        ({"min_overlap_fraction": 0.0}, "min_overlap"),
        ({"moved_volume_ratio_max": 0.5}, "moved_volume_ratio_max"),
        ({"confirm_cycles": 0}, "confirm"),
        ({"apply_updates": True}, "needs model_path"),
        ({"journal_path": ""}, "journal_path"),
        ({"object_types": ["box"], "container_types": ["box"]}, "both"),
    ],
)
def test_validate_rejects_bad_values(bad, message):
    with pytest.raises(ValueError, match=message):
        BridgeConfig.from_dict(bad).validate()


@pytest.mark.parametrize(
    "bad",
    [
        {"nope": 1},
        {"confirm_cycles": 1.5},
        {"apply_updates": "yes"},
        {"object_types": "box"},
        {"dedup_distance_m": "far"},
    ],
)
def test_from_dict_rejects_unknown_keys_and_wrong_types(bad):
    with pytest.raises(ValueError):
        BridgeConfig.from_dict(bad)


def test_integers_are_accepted_for_float_parameters():
    assert BridgeConfig.from_dict({"dedup_distance_m": 1}).dedup_distance_m == 1.0
