"""Scene YAML -> oriented-box primitives to render, and the ground truth of each object.

The format is described in the package README ("Scene YAML"). Every solid is an oriented box; a rack
is several (posts, shelves, the top evacuation slope).
"""
import re
from dataclasses import dataclass, field

import numpy as np
import yaml
from scd_common.rotations import make_transform, matrix_from_rpy, rpy_from_matrix

from . import catalog
from .geometry import pose_to_transform
from .motion import MotionError, parse_motion

TYPE_COLOURS = {
    "rack": (40, 90, 170), "small_box": (30, 110, 200), "pallet": (170, 130, 80),
    "person": (200, 150, 120), "robot": (230, 190, 40), "obstacle": (200, 50, 40),
    "box": (120, 120, 120), "floor": (110, 110, 105),
}
_ID_RE = re.compile(r"^[a-zA-Z0-9_]+$")
_OBJECT_KEYS = {"id", "type", "model", "size", "pose", "on_rack", "material", "rack", "trajectory"}
FLOOR_ID = "floor"


class SceneError(ValueError):
    """A scene description that cannot be used; the message names the object and key."""


@dataclass
class RackConfig:
    """Geometry of a gravity rack, rack frame: x along the length, y depth (picking side -y)."""

    length_m: float = 2.0
    depth_m: float = 1.2
    height_m: float = 2.0
    level_heights_m: list = field(default_factory=lambda: [0.35, 0.85])
    slope_height_m: float = 1.45
    slope_angle_deg: float = 8.0
    post_width_m: float = 0.06
    shelf_thickness_m: float = 0.03

    def validate(self):
        """Raise SceneError on non-positive sizes or shelves outside the posts."""
        for name in ("length_m", "depth_m", "height_m", "post_width_m", "shelf_thickness_m"):
            if not getattr(self, name) > 0:
                raise SceneError(f"rack {name} must be > 0, got {getattr(self, name)}")
        for h in list(self.level_heights_m) + [self.slope_height_m]:
            if not 0 < h < self.height_m:
                raise SceneError(f"rack shelf height {h} m outside (0, height_m={self.height_m})")
        if not 0 <= self.slope_angle_deg < 45:
            raise SceneError(f"rack slope_angle_deg must be in [0, 45), got {self.slope_angle_deg}")


@dataclass
class Primitive:
    """One oriented box to render. pose: world <- box frame whose origin is the box centre."""

    object_id: str
    part: str
    pose: np.ndarray
    half_extents_m: np.ndarray
    material: str = "matte"
    colour: tuple = (128, 128, 128)


@dataclass
class SceneObject:
    """A scene object: pose is world <- object frame (origin at the bottom-face centre)."""

    id: str
    type: str
    model: str
    size_m: np.ndarray
    pose: np.ndarray
    material: str
    primitives: list = field(default_factory=list)
    rack: RackConfig = None
    motion: object = None  # motion.MotionPath of a moving object (pose: at its first waypoint)

    def ground_truth(self):
        """Dict for the ground-truth YAML: resolved pose, centre, size, world AABB [m]."""
        pts = np.concatenate([corners(p) for p in self.primitives])
        centre = self.pose[:3, :3] @ np.array([0, 0, self.size_m[2] / 2]) + self.pose[:3, 3]
        return {
            "id": self.id, "type": self.type, "model": self.model,
            "pose": {"position": _floats(self.pose[:3, 3]),
                     "rpy_deg": _floats(np.degrees(rpy_from_matrix(self.pose[:3, :3])))},
            "center": _floats(centre), "size": _floats(self.size_m),
            "aabb": {"min": _floats(pts.min(axis=0)), "max": _floats(pts.max(axis=0))},
            **({"trajectory": self.motion.ground_truth()} if self.motion is not None else {}),
        }


@dataclass
class Scene:
    """Parsed scene: objects in file order plus an optional floor primitive (not an object)."""

    frame_id: str
    objects: list
    floor: Primitive = None

    def primitives(self):
        """All primitives to render, the floor last."""
        prims = [p for o in self.objects for p in o.primitives]
        return prims + ([self.floor] if self.floor is not None else [])

    def primitives_at(self, t_s):
        """The primitives at recording time t_s [s] (moving objects moved), in primitives() order."""
        if not any(o.motion is not None for o in self.objects):
            return self.primitives()
        prims = []
        for o in self.objects:
            offset = None if o.motion is None else o.motion.offset_at(t_s)
            for p in o.primitives:
                prims.append(p if offset is None else Primitive(p.object_id, p.part, offset @ p.pose,
                                                                p.half_extents_m, p.material, p.colour))
        return prims + ([self.floor] if self.floor is not None else [])

    def object(self, object_id):
        """The object with this id; raises KeyError."""
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(object_id)

    def ground_truth(self):
        """List of ground-truth dicts, one per object."""
        return [o.ground_truth() for o in self.objects]


def _floats(a):
    return [round(float(v), 6) + 0.0 for v in a]  # + 0.0 turns -0.0 into 0.0


def corners(prim):
    """(8, 3) world coordinates [m] of a primitive's box corners."""
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    local = signs * prim.half_extents_m
    return local @ prim.pose[:3, :3].T + prim.pose[:3, 3]


def load_scene(path):
    """Parse a scene YAML file. Raises SceneError (bad content) or OSError (unreadable file)."""
    with open(path) as f:
        try:
            data = yaml.safe_load(f)
        except yaml.YAMLError as e:
            raise SceneError(f"{path}: not valid YAML: {e}") from e
    return parse_scene(data)


def parse_scene(data):
    """Build a Scene from the parsed YAML dict. Raises SceneError naming the offending entry."""
    if not isinstance(data, dict) or not isinstance(data.get("objects"), list):
        raise SceneError("scene must be a mapping with an 'objects' list")
    frame_id = data.get("frame_id", "world")
    if frame_id != "world":
        raise SceneError(f"frame_id must be 'world', got {frame_id!r}")
    objects = []
    for i, entry in enumerate(data["objects"]):
        obj = _parse_object(entry, i, {o.id: o for o in objects})
        objects.append(obj)
    floor = _floor_primitive(objects) if data.get("floor", True) else None
    return Scene(frame_id=frame_id, objects=objects, floor=floor)


def _parse_object(entry, index, known):
    if not isinstance(entry, dict):
        raise SceneError(f"objects[{index}] must be a mapping")
    oid = str(entry.get("id", ""))
    where = f"object {oid or index}"
    if not _ID_RE.match(oid):
        raise SceneError(f"{where}: id must match [a-zA-Z0-9_]+")
    if oid in known or oid == FLOOR_ID:
        raise SceneError(f"{where}: duplicate or reserved id")
    unknown = set(entry) - _OBJECT_KEYS
    if unknown:
        hint = " (a bare 'on:' key reads as true in YAML 1.1: use 'on_rack:')" \
            if True in unknown else ""
        raise SceneError(f"{where}: unknown keys {sorted(map(str, unknown))}{hint}")
    otype = entry.get("type")
    if otype not in catalog.OBJECT_TYPES:
        raise SceneError(f"{where}: type must be one of {catalog.OBJECT_TYPES}, got {otype!r}")
    if otype == "rack":
        return _parse_rack(entry, oid, where)
    model, size = _object_size(entry, otype, where)
    motion = None
    if "trajectory" in entry:
        if "pose" in entry or "on_rack" in entry:
            raise SceneError(f"{where}: a moving object gives its trajectory, not pose or on_rack")
        try:
            motion, rpy = parse_motion(entry["trajectory"])
        except MotionError as e:
            raise SceneError(f"{where}: {e}") from e
        pose = pose_to_transform(motion.waypoints_m[0], rpy)
    else:
        pose = _object_pose(entry, where, known)
    material = entry.get("material", "matte")
    if material not in ("matte", "metal"):
        raise SceneError(f"{where}: material must be 'matte' or 'metal'")
    centre = pose @ make_transform(translation=[0, 0, size[2] / 2])
    prim = Primitive(oid, "", centre, size / 2, material, TYPE_COLOURS[otype])
    return SceneObject(oid, otype, model, size, pose, material, [prim], motion=motion)


def _object_size(entry, otype, where):
    model = str(entry["model"]) if "model" in entry else ""
    if "size" in entry:
        size = np.asarray(entry["size"], dtype=float)
        if size.shape != (3,) or not np.all(size > 0):
            raise SceneError(f"{where}: size must be [L, W, H] with each > 0")
        return model, size
    if otype in catalog.MODELS_BY_TYPE:
        models = catalog.MODELS_BY_TYPE[otype]
        if model not in models:
            raise SceneError(f"{where}: model {model!r} unknown; known: {sorted(models)}")
        return model, np.array(models[model])
    if otype in catalog.DEFAULT_SIZES_M:
        return model, np.array(catalog.DEFAULT_SIZES_M[otype])
    raise SceneError(f"{where}: type {otype} needs a size")


def _object_pose(entry, where, known):
    if ("pose" in entry) == ("on_rack" in entry):
        raise SceneError(f"{where}: give exactly one of 'pose' or 'on_rack'")
    if "pose" in entry:
        return _parse_pose(entry["pose"], where)
    on = entry["on_rack"]
    rack = known.get(on.get("rack")) if isinstance(on, dict) else None
    if rack is None or rack.type != "rack":
        raise SceneError(f"{where}: on_rack.rack must name a rack defined earlier in the file")
    return rack_surface_pose(rack, on.get("level", 0), float(on.get("x_m", 0.0)),
                             float(on.get("y_m", 0.0)), float(on.get("yaw_deg", 0.0)), where)


def _parse_pose(pose, where):
    try:
        position = np.asarray(pose["position"], dtype=float)
        rpy = np.asarray(pose.get("rpy_deg", [0, 0, 0]), dtype=float)
    except (KeyError, TypeError, ValueError) as e:
        raise SceneError(f"{where}: pose needs position: [x, y, z] and optional rpy_deg") from e
    if position.shape != (3,) or rpy.shape != (3,):
        raise SceneError(f"{where}: pose position and rpy_deg need 3 numbers each")
    return pose_to_transform(position, rpy)


def rack_surface_pose(rack, level, x_m, y_m, yaw_deg, where="object"):
    """World pose of a point on a rack shelf (or 'slope'), z along the surface normal.

    x_m, y_m [m] are along the rack length/depth from its centre; yaw_deg [deg] about the normal.
    Raises SceneError for a level the rack does not have.
    """
    cfg = rack.rack
    spin = make_transform(matrix_from_rpy((0, 0, np.radians(yaw_deg))))
    if level == "slope":
        a = np.radians(cfg.slope_angle_deg)
        along = (y_m + cfg.depth_m / 2) / np.cos(a)
        origin = np.array([x_m, -cfg.depth_m / 2 + along * np.cos(a),
                           cfg.slope_height_m + along * np.sin(a)])
        surface = make_transform(matrix_from_rpy((a, 0, 0)), origin)
    else:
        if not isinstance(level, int) or not 0 <= level < len(cfg.level_heights_m):
            raise SceneError(f"{where}: rack {rack.id} has levels 0..{len(cfg.level_heights_m) - 1}"
                             f" and 'slope', got {level!r}")
        surface = make_transform(translation=[x_m, y_m, cfg.level_heights_m[level]])
    return rack.pose @ surface @ spin


def _parse_rack(entry, oid, where):
    try:
        cfg = RackConfig(**(entry.get("rack") or {}))
    except TypeError as e:
        raise SceneError(f"{where}: bad rack keys: {e}") from e
    cfg.validate()
    pose = _parse_pose(entry.get("pose", {"position": [0, 0, 0]}), where)
    size = np.array([cfg.length_m, cfg.depth_m, cfg.height_m])
    obj = SceneObject(oid, "rack", "", size, pose, "metal", [], cfg)
    obj.primitives = _rack_primitives(obj)
    return obj


def post_offsets_x_m(cfg):
    """Centres of a rack's uprights along its length, in the rack frame [m]: one at each end and
    one at least every 1.2 m between (a region generator must leave them out of the free space)."""
    n_x = int(np.ceil(cfg.length_m / 1.2)) + 1
    w = cfg.post_width_m
    return np.linspace(-cfg.length_m / 2 + w / 2, cfg.length_m / 2 - w / 2, n_x)


def _rack_primitives(rack):
    cfg, prims = rack.rack, []
    colour = TYPE_COLOURS["rack"]

    def add(part, local, half):
        prims.append(Primitive(rack.id, part, rack.pose @ local, np.asarray(half), "metal", colour))

    w = cfg.post_width_m
    for i, x in enumerate(post_offsets_x_m(cfg)):
        for j, y in enumerate((-cfg.depth_m / 2 + w / 2, cfg.depth_m / 2 - w / 2)):
            add(f"post_{i}_{j}", make_transform(translation=[x, y, cfg.height_m / 2]),
                [w / 2, w / 2, cfg.height_m / 2])
    t = cfg.shelf_thickness_m
    for k, h in enumerate(cfg.level_heights_m):
        add(f"shelf_{k}", make_transform(translation=[0, 0, h - t / 2]),
            [cfg.length_m / 2, cfg.depth_m / 2, t / 2])
    a = np.radians(cfg.slope_angle_deg)
    run = cfg.depth_m / np.cos(a)
    rot = matrix_from_rpy((a, 0, 0))
    front_top = np.array([0, -cfg.depth_m / 2, cfg.slope_height_m])
    centre = front_top + rot @ np.array([0, run / 2, -t / 2])
    add("slope", make_transform(rot, centre), [cfg.length_m / 2, run / 2, t / 2])
    return prims


def _floor_primitive(objects, margin_m=6.0, thickness_m=0.05):
    """A floor slab (top at z = 0) under every object plus a margin, so aisles are covered."""
    pts = np.concatenate([corners(p) for o in objects for p in o.primitives]) \
        if objects else np.zeros((1, 3))
    lo, hi = pts[:, :2].min(axis=0) - margin_m, pts[:, :2].max(axis=0) + margin_m
    centre = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, -thickness_m / 2])
    half = np.array([(hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2, thickness_m / 2])
    return Primitive(FLOOR_ID, "", make_transform(translation=centre), half, "matte",
                     TYPE_COLOURS["floor"])
