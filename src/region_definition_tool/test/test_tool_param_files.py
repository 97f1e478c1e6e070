"""The documented parameter files list exactly the fields (and defaults) of the node Configs."""
import dataclasses
import os

import yaml

from region_definition_tool.region_node import RegionToolConfig
from region_definition_tool.searchable_space_node import SearchableToolConfig

CONFIG_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "config")


def _load(name):
    with open(os.path.join(CONFIG_DIR, name)) as f:
        return yaml.safe_load(f)


def test_region_tool_param_file_matches_config():
    assert _load("region_tool.yaml") == dataclasses.asdict(RegionToolConfig())


def test_searchable_space_tool_param_file_matches_config():
    assert _load("searchable_space_tool.yaml") == dataclasses.asdict(SearchableToolConfig())
