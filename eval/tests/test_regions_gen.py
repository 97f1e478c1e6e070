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


def _free_boxes(doc):
    out = []
    for r in doc["regions"].values():
        if r["state"] == "free":
            lo = [c - s / 2 for c, s in zip(r["center"], r["size"])]
            hi = [c + s / 2 for c, s in zip(r["center"], r["size"])]
            out.append(Box(r["name"], tuple(lo), tuple(hi)))
    return out


def test_levels_are_free_to_the_rack_front_except_at_the_uprights_and_floor_areas_but_for_pallets():
    from scenario_sim.scene import load_scene, post_offsets_x_m
    scene_path = os.path.join(SECOND, "aisle_a.yaml")
    scene = load_scene(scene_path)
    truth = {"scene": scene_path, "objects": scene.ground_truth()}
    areas = (((-3.5, -0.65, 0.06), (-2.1, 0.65, 1.9)), ((2.1, -0.65, 0.06), (3.5, 0.65, 1.9)))
    free = _free_boxes(regions_from_truth(truth, floor_areas=areas))
    rack = next(o for o in scene.objects if o.type == "rack")
    geo, (x0, y0) = rack.rack, rack.pose[:2, 3]
    front_y = y0 - geo.depth_m / 2
    level_free = [b for b in free if b.id.startswith(f"rack {rack.id}")]
    # A box's front face stands at the rack front: its leaves must lie in a free region.
    assert min(b.min[1] for b in level_free) < front_y + 0.05
    for x in post_offsets_x_m(geo):   # no free region over any upright
        post = Box("post", (x0 + x - geo.post_width_m / 2, front_y, 0.0),
                   (x0 + x + geo.post_width_m / 2, front_y + geo.post_width_m, geo.height_m))
        assert not any(b.overlaps(post) for b in level_free)
    floor = [b for b in free if b.id.startswith("floor area")]
    pallets = [Box(o["id"], tuple(o["aabb"]["min"]), tuple(o["aabb"]["max"]))
               for o in truth["objects"] if o["type"] == "pallet"]
    assert floor and pallets
    assert not any(f.overlaps(p) for f in floor for p in pallets)
