"""Regions from the World Model: occupied boxes, free remainder of containers, YAML format."""

import itertools

import pytest
import yaml
from scd_common.boxes import Box

from wm_json_bridge.cli import regions_main
from wm_json_bridge.model import WorldModel
from wm_json_bridge.regions import RegionConfig, generate_regions

NO_MARGIN = RegionConfig(margin_m=0.0, min_size_m=1e-6)


def test_each_object_becomes_an_occupied_region_with_its_world_bounds(tiny):
    regions, _ = generate_regions(WorldModel.from_dict(tiny), NO_MARGIN)
    occ = [r for r in regions if r.state == "occupied"]
    assert [r.id for r in occ] == ["box_1"]
    assert occ[0].box.min == pytest.approx((0.6, -0.1, 0.3))
    assert occ[0].box.max == pytest.approx((0.8, 0.1, 0.5))
    assert occ[0].name == "box box_1 on rack rack_a level 0"


def test_free_regions_tile_the_level_minus_the_box_exactly(tiny):
    model = WorldModel.from_dict(tiny)
    regions, _ = generate_regions(model, NO_MARGIN)
    free = [r.box for r in regions if r.state == "free"]
    level = model.world_aabb("rack_a_l0")
    box = model.world_aabb("box_1")
    assert sum(b.volume_m3 for b in free) == pytest.approx(level.volume_m3 - box.volume_m3)
    for a, b in itertools.combinations(free + [box], 2):
        assert a.overlap_volume_m3(b) == pytest.approx(0.0, abs=1e-12)
    assert all(level.intersection(b) == b for b in free)


def test_margin_shrinks_every_region(tiny):
    regions, _ = generate_regions(WorldModel.from_dict(tiny), RegionConfig(margin_m=0.02))
    box = next(r for r in regions if r.id == "box_1").box
    assert box.size == pytest.approx((0.16, 0.16, 0.16))
    level = Box((0.5, -0.25, 0.3), (1.5, 0.25, 0.7)).grown(-0.02)
    assert all(level.intersection(r.box) == r.box for r in regions if r.state == "free")


def test_tilted_container_gets_no_free_regions_but_a_warning(tiny):
    tiny["nodes"][2]["origin"]["rpy"] = [0.14, 0, 0]
    regions, warnings = generate_regions(WorldModel.from_dict(tiny))
    assert not [r for r in regions if r.state == "free"]
    assert any("rack_a_l0 is not axis-aligned" in w for w in warnings)
    assert [r.id for r in regions] == ["box_1"]


def test_example_model_regions(example_path):
    model = WorldModel.load(example_path)
    regions, warnings = generate_regions(model)
    occ = {r.id for r in regions if r.state == "occupied"}
    assert occ == {n.id for n in model.of_type(["box", "pallet"])}
    free_containers = {r.node_id for r in regions if r.state == "free"}
    assert free_containers == {"rack_r1_l0", "rack_r1_l1", "rack_r2_l0", "rack_r2_l1", "floor_f1"}
    assert len(warnings) == 2  # the two evacuation slopes are tilted
    for a, b in itertools.combinations(regions, 2):
        assert a.box.overlap_volume_m3(b.box) == 0.0, "%s overlaps %s" % (a.id, b.id)


def test_cli_writes_the_shared_regions_yaml(tmp_path, example_path):
    out = tmp_path / "regions.yaml"
    assert regions_main([example_path, "--out", str(out)]) == 0
    doc = yaml.safe_load(out.read_text())
    assert doc["frame_id"] == "world"
    r = doc["regions"]["box_b3"]
    assert set(r) == {"name", "center", "size", "state"}
    assert r["state"] == "occupied" and all(s > 0 for s in r["size"]) and len(r["center"]) == 3
    assert all(k.replace("_", "").isalnum() for k in doc["regions"])


def test_cli_reports_an_invalid_model(tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "stamina_world_model"}')
    assert regions_main([str(bad)]) == 1
    assert "is invalid" in capsys.readouterr().err
