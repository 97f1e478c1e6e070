"""A regions model (shared Regions YAML format) from a scene's ground truth, as a World Model
region generator would make it (wm_json_bridge.regions: containers minus their objects): every
box/pallet an occupied region; the rest of each rack level (its whole depth, between the
uprights), of each floor area and the aisle in front of the racks free."""
import yaml

CLEARANCE_M = 0.03   # regions stop this short of objects, so neighbours' cells do not count


def _region(name, lo, hi, state):
    centre = [round(float(a + b) / 2, 4) for a, b in zip(lo, hi)]
    size = [round(float(b - a), 4) for a, b in zip(lo, hi)]
    return {"name": name, "center": centre, "size": size, "state": state}


def _free_intervals(lo, hi, taken):
    """Sub-intervals of [lo, hi] not covered by the (a, b) intervals in taken (with clearance)."""
    out, x = [], lo
    for a, b in sorted(taken):
        if a - CLEARANCE_M > x + 0.05:
            out.append((x, a - CLEARANCE_M))
        x = max(x, b + CLEARANCE_M)
    if hi > x + 0.05:
        out.append((x, hi))
    return out


def regions_from_truth(truth, aisle=None, floor_areas=()):
    """Regions dict ({frame_id, regions}) from a parsed truth YAML document.

    truth: scenario_sim truth with racks (their level heights are read from the scene file it
    names); aisle: optional (min, max) of a free aisle box [m]; floor_areas: (min, max) boxes
    where pallets stand [m], free but for the objects whose centre lies in them (cut along x).
    """
    from scenario_sim.scene import load_scene, post_offsets_x_m   # the scene's rack geometry
    scene = load_scene(truth["scene"])
    objects = [o for o in truth["objects"] if o["type"] not in ("rack", "floor")]
    regions = {}
    for o in objects:
        lo = [v + CLEARANCE_M for v in o["aabb"]["min"]]
        hi = [v - CLEARANCE_M for v in o["aabb"]["max"]]
        regions[f"occ_{o['id']}"] = _region(f"{o['type']} {o['id']}", lo, hi, "occupied")
    for rack in (o for o in scene.objects if o.type == "rack"):
        geo, (x0, y0) = rack.rack, rack.pose[:2, 3]
        tops = list(geo.level_heights_m) + [geo.slope_height_m]
        for level, (z0, z1) in enumerate(zip(tops, tops[1:])):
            z_hi = z1 - geo.shelf_thickness_m - CLEARANCE_M
            on_level = [(o["aabb"]["min"][0], o["aabb"]["max"][0]) for o in objects
                        if abs(o["aabb"]["min"][2] - z0) < 0.02
                        and x0 - geo.length_m / 2 < o["center"][0] < x0 + geo.length_m / 2]
            on_level += [(x0 + x - geo.post_width_m / 2, x0 + x + geo.post_width_m / 2)
                         for x in post_offsets_x_m(geo)]   # uprights, the middle ones too
            lo_x = x0 - geo.length_m / 2 + geo.post_width_m + CLEARANCE_M
            hi_x = x0 + geo.length_m / 2 - geo.post_width_m - CLEARANCE_M
            for k, (a, b) in enumerate(_free_intervals(lo_x, hi_x, on_level)):
                lo = [a, y0 - geo.depth_m / 2 + CLEARANCE_M, z0 + CLEARANCE_M]
                hi = [b, y0 + geo.depth_m / 2 - CLEARANCE_M, z_hi]
                regions[f"free_{rack.id}_l{level}_{k}"] = _region(
                    f"rack {rack.id} level {level} free", lo, hi, "free")
    for n, (lo_a, hi_a) in enumerate(floor_areas):
        inside = [(o["aabb"]["min"][0], o["aabb"]["max"][0]) for o in objects
                  if all(lo_a[i] < o["center"][i] < hi_a[i] for i in range(2))]
        for k, (a, b) in enumerate(_free_intervals(lo_a[0] + CLEARANCE_M, hi_a[0] - CLEARANCE_M, inside)):
            lo = [a, lo_a[1] + CLEARANCE_M, lo_a[2] + CLEARANCE_M]
            hi = [b, hi_a[1] - CLEARANCE_M, hi_a[2] - CLEARANCE_M]
            regions[f"free_floor{n}_{k}"] = _region(f"floor area {n} free", lo, hi, "free")
    if aisle:
        regions["free_aisle"] = _region("aisle", aisle[0], aisle[1], "free")
    return {"frame_id": "world", "regions": regions}


def write_regions(path, doc):
    """Write the regions YAML (rosparam-compatible)."""
    with open(path, "w") as f:
        yaml.safe_dump(doc, f, default_flow_style=None, sort_keys=False)
