"""The simulator's reality built from the World Model matches the model (scenario_sim parses it)."""

import numpy as np
import pytest
import yaml

from scenario_sim.scene import corners, parse_scene
from wm_json_bridge.model import WorldModel
from wm_json_bridge.regions import generate_regions
from wm_json_bridge.scene import world_model_to_scene


@pytest.fixture
def model_and_scene(example_path):
    model = WorldModel.load(example_path)
    doc, warnings = world_model_to_scene(model)
    assert warnings == []
    # Through YAML text, as the CLI writes it, so quoting of keys like "06422" is exercised.
    return model, parse_scene(yaml.safe_load(yaml.safe_dump(doc, sort_keys=False)))


def test_every_box_and_pallet_has_the_model_bounds_in_the_simulator(model_and_scene):
    model, scene = model_and_scene
    for node in model.of_type(["box", "pallet"]):
        truth = scene.object(node.id).ground_truth()["aabb"]
        box = model.world_aabb(node.id)
        np.testing.assert_allclose(truth["min"], box.min, atol=1e-5, err_msg=node.id)
        np.testing.assert_allclose(truth["max"], box.max, atol=1e-5, err_msg=node.id)


def test_free_regions_do_not_touch_the_simulated_rack_structure(model_and_scene):
    model, scene = model_and_scene
    regions, _ = generate_regions(model)
    free = [r.box for r in regions if r.state == "free"]
    for rack_id in ("rack_r1", "rack_r2"):
        for prim in scene.object(rack_id).primitives:
            pts = corners(prim)
            lo, hi = pts.min(axis=0), pts.max(axis=0)
            for box in free:
                overlap = np.minimum(hi, box.max) - np.maximum(lo, box.min)
                assert not np.all(overlap > 0), "%s %s overlaps a free region" % (
                    rack_id,
                    prim.part,
                )

