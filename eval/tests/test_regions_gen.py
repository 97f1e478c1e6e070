"""Regions generated from a scene's truth: objects occupied, the rest of each level free."""
import os

from scd_eval.geometry import Box
from scd_eval.regions import regions_from_truth

SECOND = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                      "scenarios", "second")


def test_every_object_is_occupied_and_no_free_region_touches_one():
    from scenario_sim.scene import load_scene
    scene = os.path.join(SECOND, "aisle_a.yaml")
    truth = {"scene": scene, "objects": load_scene(scene).ground_truth()}
    doc = regions_from_truth(truth, aisle=((-2, -1.45, 0.1), (2, -0.7, 1.8)))
    regions = doc["regions"]
    objects = [o for o in truth["objects"] if o["type"] != "rack"]
    assert {f"occ_{o['id']}" for o in objects} <= set(regions)
    boxes = [Box(o["id"], tuple(o["aabb"]["min"]), tuple(o["aabb"]["max"])) for o in objects]
    free = [r for r in regions.values() if r["state"] == "free"]
    assert len(free) >= 5 and "free_aisle" in regions
    for r in free:
        lo = [c - s / 2 for c, s in zip(r["center"], r["size"])]
        hi = [c + s / 2 for c, s in zip(r["center"], r["size"])]
        assert all(s > 0 for s in r["size"])
        assert not any(b.overlaps(Box(r["name"], lo, hi)) for b in boxes), r["name"]
