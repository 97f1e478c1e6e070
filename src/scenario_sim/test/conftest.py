"""Shared fixtures: the package's core is importable straight from the source tree."""
import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "src"))
REPO_ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
EXAMPLE_SCENE = os.path.join(REPO_ROOT, "config", "scenes", "one_rack.yaml")


@pytest.fixture
def example_scene_path():
    return EXAMPLE_SCENE
