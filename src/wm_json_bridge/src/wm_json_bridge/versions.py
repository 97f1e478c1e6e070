"""World Model version files and applying confirmed updates to a model.

Versions are ``<dir>/<stem>.v<N>.json`` (N = the model's ``version``). Each is written atomically
(temporary file in the same directory, fsync, rename, fsync of the directory), never over an
existing file, so a crash leaves either the old set of versions or the old set plus one complete
new file; older versions stay for audit and rollback.
"""

import os
import re
import tempfile

from . import geometry, transforms
from .jsonfmt import dumps
from .model import Node


def version_path(directory, stem, version):
    return os.path.join(directory, "%s.v%d.json" % (stem, version))


def latest_version(directory, stem):
    """(version, path) of the newest version file, or None when there is none."""
    if not os.path.isdir(directory):
        return None
    pattern = re.compile(r"^%s\.v(\d+)\.json$" % re.escape(stem))
    found = [
        (int(m.group(1)), os.path.join(directory, name))
        for name in os.listdir(directory)
        for m in [pattern.match(name)]
        if m
    ]
    return max(found) if found else None


def write_version(model, directory, stem):
    """Writes ``model`` as version file ``model.version``; returns its path.

    Raises FileExistsError if that version exists already, OSError on I/O errors.
    """
    os.makedirs(directory, exist_ok=True)
    path = version_path(directory, stem, model.version)
    if os.path.exists(path):
        raise FileExistsError("World Model version file %s exists already" % path)
    fd, tmp = tempfile.mkstemp(prefix=".%s." % stem, suffix=".tmp", dir=directory)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(dumps(model.to_dict()) + "\n")
            f.flush()
            os.fsync(f.fileno())
        os.rename(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    dfd = os.open(directory, os.O_RDONLY)
    try:
        os.fsync(dfd)
    finally:
        os.close(dfd)
    return path


def apply_update(model, track_id, attribution, detection):
    """Edits ``model`` in place for one confirmed inconsistency; returns a history entry dict,
    or None when the update does not change the model (e.g. the exceeding side of a move)."""
    kind = attribution.get("type")
    obj = attribution.get("object_id")
    if kind == "object_missing" and obj in model.nodes:
        model.remove_subtree(obj)
        return {"track_id": track_id, "action": "remove", "object_id": obj}
    if kind == "object_moved" and attribution.get("role") == "missing" and obj in model.nodes:
        model.translate_in_world(obj, attribution["displacement"])
        return {
            "track_id": track_id,
            "action": "move",
            "object_id": obj,
            "displacement": attribution["displacement"],
        }
    if kind == "unknown_object":
        node = _unknown_node(model, track_id, attribution.get("container_id"), detection)
        model.add_node(node)
        return {"track_id": track_id, "action": "add", "object_id": node.id}
    return None


def _unknown_node(model, track_id, container_id, det):
    """A world-axis-aligned box node for an unknown object, under its container (or the root)."""
    parent = container_id if container_id in model.nodes else model.root.id
    box = geometry.Aabb(tuple(det.min), tuple(det.max))
    to_parent = transforms.invert(model.world_transform(parent))
    xyz = transforms.apply(to_parent, box.center)
    rpy = transforms.rpy_from_rotation(to_parent[:3, :3])
    sx, sy, sz = (max(s, 1e-3) for s in box.size)
    return Node(
        id="unknown_%d" % track_id,
        name="unknown_object",
        parent=parent,
        xyz=tuple(float(v) for v in xyz),
        rpy=tuple(rpy),
        polyline=geometry.rectangle(sx, sy),
        height=sz,
        properties={"source_track_id": track_id},
    )
