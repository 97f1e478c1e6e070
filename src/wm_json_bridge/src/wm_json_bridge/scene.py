"""World Model -> scenario_sim scene YAML (format: src/scenario_sim/README.md "Scene YAML").

The simulator renders "reality" from the same World Model the detector and the bridge use, with
optional edits (remove an object, move it, add a box) that make the reality differ on purpose.

Frame conventions that differ between the two formats:
- World Model origins sit at the centre of the bounding volume (z in [-h/2, h/2]); scene poses
  are the centre of the bottom face. A node's scene position is its world transform applied to
  (0, 0, -h/2).
- World Model angles are radians; scene angles are degrees (both fixed-axis roll, pitch, yaw).
- Scene racks carry their shelf geometry; it is rebuilt from the rack's ``rack_level`` children
  (integer ``level`` property: a horizontal shelf whose bottom face is the shelf top surface;
  ``level: "slope"``: the tilted evacuation slope).
"""

import math
from dataclasses import dataclass, field

import numpy as np
from scd_common import rotations
from scenario_sim.catalog import PALLETS_M, SMALL_BOXES_M

#: World Model node type -> scene object type. Types not listed (world, aisle, rack_level,
#: floor_area, part) are structure or too small to render and are skipped.
SCENE_TYPES = {
    "rack": "rack",
    "box": "small_box",
    "pallet": "pallet",
    "person": "person",
    "robot": "robot",
    "obstacle": "obstacle",
    "unknown_object": "box",
}

#: scenario_sim catalogue [L, W, H] in m (SPEC §6), for --add-box MODEL and for `model:` keys: the
#: simulator's own table, so the two never disagree.
CATALOGUE = {**SMALL_BOXES_M, **PALLETS_M}


@dataclass
class AddedBox:
    id: str
    model: str  # catalogue key, or "" when size is given
    size: tuple  # [L, W, H] m
    position: tuple  # bottom-face centre in world [m]
    yaw_deg: float = 0.0


@dataclass
class SceneEdits:
    remove: list = field(default_factory=list)
    move: dict = field(default_factory=dict)  # id -> (dx, dy, dz) [m] in world
    add: list = field(default_factory=list)  # AddedBox


def parse_edits(remove, move, add_box):
    """Parses the CLI edit strings; ValueError with the offending text on bad syntax."""
    edits = SceneEdits(remove=list(remove))
    for text in move:
        oid, _, vec = text.partition(":")
        edits.move[oid] = _floats(vec, 3, text)
    for text in add_box:
        parts = text.split(":")
        if len(parts) not in (3, 4) or not parts[0]:
            raise ValueError("--add-box %r: expected ID:MODEL:X,Y,Z[:YAW_DEG]" % text)
        oid, model = parts[0], parts[1]
        if model in CATALOGUE:
            size = CATALOGUE[model]
        else:
            size = _floats(model.replace("x", ","), 3, text)
            model = ""
        pos = _floats(parts[2], 3, text)
        yaw = _floats(parts[3], 1, text)[0] if len(parts) == 4 else 0.0
        edits.add.append(AddedBox(oid, model, size, pos, yaw))
    return edits


def describe_edits(edits):
    parts = ["removed %s" % i for i in edits.remove]
    parts += ["moved %s by %s" % (i, list(d)) for i, d in edits.move.items()]
    parts += ["added %s at %s" % (b.id, list(b.position)) for b in edits.add]
    return (", " + ", ".join(parts)) if parts else ""


def world_model_to_scene(model, edits=None):
    """Scene document (dict) of a World Model after ``edits``. Returns (scene, warnings).

    Raises ValueError when an edit names an unknown object or adds a duplicate id.
    """
    edits = edits or SceneEdits()
    model = model.copy()
    _apply_edits(model, edits)
    objects, warnings = [], []
    for node in model.of_type(SCENE_TYPES):
        if not node.has_volume:
            warnings.append("%s has no bounding volume; not in the scene" % node.id)
            continue
        obj = _scene_object(model, node, warnings)
        objects.append(obj)
    ids = {o["id"] for o in objects}
    for box in edits.add:
        if box.id in ids or box.id in model.nodes:
            raise ValueError("--add-box id %r already exists" % box.id)
        objects.append(_added_box(box))
    return {"frame_id": model.frame_id, "objects": objects}, warnings


def _apply_edits(model, edits):
    for oid in edits.remove:
        if oid not in model.nodes:
            raise ValueError("--remove %r: no such node in the World Model" % oid)
        model.remove_subtree(oid)
    for oid, delta in edits.move.items():
        if oid not in model.nodes:
            raise ValueError("--move %r: no such node in the World Model" % oid)
        model.translate_in_world(oid, delta)


def _scene_object(model, node, warnings):
    tf = model.world_transform(node.id)
    bottom = rotations.apply_transform(tf, [0.0, 0.0, -node.height / 2.0])
    length, width = _rectangle_size(node, warnings)
    obj = {"id": node.id, "type": SCENE_TYPES[node.name]}
    model_key = node.properties.get("model")
    if model_key in CATALOGUE and obj["type"] in ("small_box", "pallet"):
        obj["model"] = model_key
    obj["pose"] = {
        "position": [_clean(v, 6) for v in bottom],
        "rpy_deg": [_clean(math.degrees(a), 4) for a in rotations.rpy_from_matrix(tf[:3, :3])],
    }
    if obj["type"] == "rack":
        obj["rack"] = _rack_geometry(model, node, length, width)
    else:
        obj["size"] = [round(length, 6), round(width, 6), round(node.height, 6)]
    return obj


def _rectangle_size(node, warnings):
    """Extent of the polyline along local x and y; warns when it is not an axis rectangle."""
    pts = np.asarray(node.polyline[:-1], dtype=float)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    corners = {(round(x, 6), round(y, 6)) for x, y in pts}
    expected = {(round(x, 6), round(y, 6)) for x in (lo[0], hi[0]) for y in (lo[1], hi[1])}
    if corners != expected or np.max(np.abs(lo + hi)) > 1e-6:
        warnings.append(
            "%s: bounding polyline is not a rectangle centred on the origin; the scene uses "
            "its x/y extent" % node.id
        )
    return float(hi[0] - lo[0]), float(hi[1] - lo[1])


def _rack_geometry(model, rack, length, depth):
    geo = {"length_m": round(length, 6), "depth_m": round(depth, 6), "height_m": rack.height}
    shelves = []
    for cid in rack.children:
        level = model.nodes[cid]
        if level.name != "rack_level" or not level.has_volume:
            continue
        tf = model.relative_transform(rack.id, cid)
        if level.properties.get("level") == "slope":
            geo.update(_slope_geometry(tf, level, rack, depth))
        else:
            bottom_z = rotations.apply_transform(tf, [0.0, 0.0, -level.height / 2.0])[2]
            shelves.append(round(float(bottom_z) + rack.height / 2.0, 6))
    if shelves:
        geo["level_heights_m"] = sorted(shelves)
    for key in ("post_width_m", "shelf_thickness_m"):
        if key in rack.properties:
            geo[key] = rack.properties[key]
    return geo


def _slope_geometry(tf, level, rack, depth):
    """Front-edge height and angle of the slope's top surface (the level's bottom face)."""
    p0 = rotations.apply_transform(tf, [0.0, 0.0, -level.height / 2.0])
    normal = tf[:3, :3] @ np.array([0.0, 0.0, 1.0])
    y_front = -depth / 2.0
    # Plane through p0 with this normal, evaluated at the rack's front edge (x = 0, y = -D/2).
    z_front = p0[2] - normal[1] * (y_front - p0[1]) / normal[2]
    angle = math.degrees(math.atan2(-normal[1], normal[2]))
    return {
        "slope_height_m": _clean(z_front + rack.height / 2.0, 6),
        "slope_angle_deg": _clean(angle, 4),
    }


def _added_box(box):
    obj = {"id": box.id, "type": "small_box"}
    if box.model:
        obj["model"] = box.model
    else:
        obj["size"] = [float(v) for v in box.size]
    obj["pose"] = {"position": [float(v) for v in box.position], "rpy_deg": [0.0, 0.0, box.yaw_deg]}
    return obj


def _clean(value, digits):
    """Rounded float without the '-0.0' that rounding tiny negatives gives."""
    return round(float(value), digits) + 0.0


def _floats(text, n, context):
    try:
        vals = [float(v) for v in text.split(",")]
    except ValueError:
        vals = []
    if len(vals) != n or not all(math.isfinite(v) for v in vals):
        raise ValueError("%r: expected %d comma-separated numbers" % (context, n))
    return vals
