"""World Model version files and applying confirmed updates to a model.

Versions are ``<dir>/<stem>.v<N>.json`` (N = the model's ``version``). Each is written atomically
(scd_common.atomic_io: temporary file, fsync, hard link into place, fsync of the directory),
never over an existing file, not even one a racing writer just made, so a crash leaves either
the old set of versions or the old set plus one complete new file; older versions stay for audit
and rollback.
"""

import os
import re

from scd_common import rotations
from scd_common.atomic_io import write_atomic

from . import geometry
from .journal import JOURNAL_MODE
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
    try:
        write_atomic(path, dumps(model.to_dict()) + "\n", exclusive=True, mode=JOURNAL_MODE)
    except FileExistsError:
        raise FileExistsError("World Model version file %s exists already" % path) from None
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
    # Bounds, not a Box: a detection one cell layer thick is flat, and still gets a node.
    center = [(a + b) / 2.0 for a, b in zip(det.min, det.max)]
    to_parent = rotations.invert_transform(model.world_transform(parent))
    xyz = rotations.apply_transform(to_parent, center)
    rpy = rotations.rpy_from_matrix(to_parent[:3, :3])
    sx, sy, sz = (max(b - a, 1e-3) for a, b in zip(det.min, det.max))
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
