import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))
import fixture_tool  # noqa: E402


@pytest.fixture(scope="session")
def fixtures(tmp_path_factory):
    """Directory of trees written by liboctomap: scene.{ot,bt}, empty.{ot,bt}, color.ot."""
    directory = tmp_path_factory.mktemp("octomap_fixtures")
    fixture_tool.run("write", directory)
    return directory
