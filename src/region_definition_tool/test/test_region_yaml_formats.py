"""The shared searchable-space and regions YAML formats: round trips and clear errors."""
import errno
import os
import stat

import pytest
import yaml
from scd_common.boxes import Box
from scd_common.testing.files import load_error

from region_definition_tool.regions import OCCUPIED, RegionSet, load_regions, save_regions
from region_definition_tool.searchable_space import (SearchableSpace, load_searchable_space,
                                                     save_searchable_space)
from region_definition_tool.yaml_io import FormatError


def test_searchable_space_round_trip(tmp_path):
    path = str(tmp_path / "space.yaml")
    save_searchable_space(path, SearchableSpace(Box((-1, -2, 0), (3, 2, 1.5)), "world"))
    raw = yaml.safe_load(open(path))
    assert raw == {"frame_id": "world", "min": [-1.0, -2.0, 0.0], "max": [3.0, 2.0, 1.5]}
    space = load_searchable_space(path)
    assert space.box.min == pytest.approx((-1, -2, 0)) and space.box.max == pytest.approx((3, 2, 1.5))


def _sample_regions():
    regions = RegionSet("world")
    regions.add(Box.from_center_size((1, 0, 0.5), (0.6, 0.4, 0.3)), name="rack R1 level 2")
    regions.add(Box.from_center_size((2, 0, 0.5), (0.6, 0.4, 0.3)), state=OCCUPIED)
    return regions


def test_regions_round_trip(tmp_path):
    path = str(tmp_path / "regions.yaml")
    save_regions(path, _sample_regions())
    loaded = load_regions(path)
    assert loaded.to_dict() == _sample_regions().to_dict()
    raw = yaml.safe_load(open(path))
    assert raw["regions"]["region_1"] == {"name": "rack R1 level 2", "center": [1.0, 0.0, 0.5],
                                          "size": [0.6, 0.4, 0.3], "state": "free"}
    assert raw["regions"]["region_2"]["state"] == "occupied"


def test_duplicate_gets_fresh_id_and_sits_beside_the_original():
    regions = _sample_regions()
    copy = regions.duplicate("region_1")
    assert copy.region_id == "region_3"
    assert copy.box.center == pytest.approx((1.6, 0.0, 0.5))
    assert copy.box.size == pytest.approx((0.6, 0.4, 0.3))


def test_regions_file_is_rosparam_loadable_text(tmp_path):
    # rosparam parses with its own YAML loader; the file must not need Python-specific tags.
    path = str(tmp_path / "regions.yaml")
    save_regions(path, _sample_regions())
    text = open(path).read()
    assert "!!" not in text
    assert yaml.load(text, Loader=yaml.BaseLoader)["regions"]["region_2"]["state"] == "occupied"


@pytest.mark.parametrize("content,message", [
    ("frame_id: world\nmin: [0, 0, 0]\n", "missing key"),
    ("frame_id: world\nmin: [0, 0, 0]\nmax: [1, 0, 1]\n", "max must be > min"),
    ("frame_id: world\nmin: [0, 0]\nmax: [1, 1, 1]\n", "3 elements"),
    ("[1, 2, 3]\n", "expected a mapping"),
    ("min: [0, 0, 0\n", "not valid YAML"),
])
def test_invalid_searchable_yaml_gives_clear_error(tmp_path, content, message):
    path = tmp_path / "bad.yaml"
    assert str(path) in str(load_error(load_searchable_space, path, content, FormatError, message))


@pytest.mark.parametrize("content,message", [
    ("regions:\n  r1: {center: [0, 0, 0], size: [1, 0, 1], state: free}\n", "region r1: size must be > 0"),
    ("regions:\n  r1: {center: [0, 0, 0], size: [1, 1, 1], state: maybe}\n", "state must be one of"),
    ("regions:\n  r1: {center: [0, 0, 0], state: free}\n", r"missing key\(s\) \['size'\]"),
    ("regions:\n  bad-id: {center: [0, 0, 0], size: [1, 1, 1], state: free}\n", "must match"),
    ("regions: [1, 2]\n", "expected a mapping"),
])
def test_invalid_regions_yaml_gives_clear_error(tmp_path, content, message):
    load_error(load_regions, tmp_path / "bad.yaml", content, FormatError, message)


def test_missing_file_gives_clear_error(tmp_path):
    with pytest.raises(FormatError, match="cannot read"):
        load_regions(str(tmp_path / "nope.yaml"))


def test_empty_regions_file_is_an_empty_set(tmp_path):
    path = tmp_path / "empty.yaml"
    path.write_text("frame_id: map\nregions: {}\n")
    loaded = load_regions(str(path))
    assert len(loaded) == 0 and loaded.frame_id == "map"


def test_config_yaml_examples_parse():
    # The example files shipped in config/ follow the same format.
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")
    assert len(load_regions(f"{root}/config/regions_example.yaml")) >= 1
    load_searchable_space(f"{root}/config/searchable_space_example.yaml")


def test_failed_save_keeps_the_old_file_and_leaves_no_temporary(tmp_path, monkeypatch):
    path = tmp_path / "space.yaml"
    save_searchable_space(str(path), SearchableSpace(Box((0, 0, 0), (1, 1, 1)), "world"))
    before = path.read_text()
    assert stat.S_IMODE(path.stat().st_mode) == 0o644  # the detector may run as another user

    def failing_replace(src, dst):
        raise OSError(errno.EIO, "Input/output error")

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(FormatError, match="cannot write"):
        save_searchable_space(str(path), SearchableSpace(Box((0, 0, 0), (2, 2, 2)), "world"))
    assert path.read_text() == before
    assert os.listdir(tmp_path) == ["space.yaml"]
