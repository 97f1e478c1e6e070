"""The World Model scene graph: load, validate, query world poses and bounds, save.

A World Model file is a JSON object (see ``schema.py`` and the package README)::

    {"format": "stamina_world_model", "version": 3, "frame_id": "world",
     "nodes": [{"id": "world", "name": "world", "parent": null, "children": ["aisle_a"],
                "origin": {"xyz": [0, 0, 0], "rpy": [0, 0, 0]}, "boundingVolume": null}, ...]}

Validation collects every problem it finds and raises one ``WorldModelError`` listing them, each
prefixed with the offending node, so a hand-edited file can be fixed in one pass.
"""

import copy
import json
import math
from dataclasses import dataclass, field

import jsonschema
import numpy as np
from scd_common import rotations
from scd_common.boxes import Box

from . import geometry
from .schema import FORMAT_NAME, WORLD_MODEL_SCHEMA


class WorldModelError(ValueError):
    """The World Model document is invalid; ``problems`` lists every reason found."""

    def __init__(self, problems, source="world model"):
        self.problems = list(problems)
        super().__init__("%s is invalid:\n  - %s" % (source, "\n  - ".join(self.problems)))


@dataclass
class Node:
    """One scene-graph node (dissertation Table 3). Lengths [m], angles [rad]."""

    id: str
    name: str
    parent: object  # str or None for the root
    xyz: tuple
    rpy: tuple
    polyline: object = None  # list of [x, y] (closed) or None: a pure frame, no volume
    height: float = 0.0
    properties: dict = field(default_factory=dict)
    children: list = field(default_factory=list)

    @property
    def has_volume(self):
        return self.polyline is not None

    def local_transform(self):
        return rotations.transform_from_xyz_rpy(self.xyz, self.rpy)

    def to_dict(self):
        doc = {
            "id": self.id,
            "name": self.name,
            "parent": self.parent,
            "children": list(self.children),
            "origin": {"xyz": list(self.xyz), "rpy": list(self.rpy)},
            "boundingVolume": None
            if self.polyline is None
            else {"polyline": [list(p) for p in self.polyline], "height": self.height},
        }
        if self.properties:
            doc["properties"] = copy.deepcopy(self.properties)
        return doc


class WorldModel:
    """A validated World Model. Build with ``load()`` / ``from_dict()``; query by node id."""

    def __init__(self, frame_id, version, nodes, description="", history=None):
        self.frame_id = frame_id
        self.version = version
        self.description = description
        self.history = list(history or [])
        self.nodes = {n.id: n for n in nodes}
        self._order = [n.id for n in nodes]
        self._tf_cache = {}

    # ---- construction -------------------------------------------------------------------------
    @staticmethod
    def load(path):
        """Reads and validates a World Model JSON file.

        Raises WorldModelError (invalid content, with every problem listed) or OSError.
        """
        with open(path, "r", encoding="utf-8") as f:
            try:
                doc = json.load(f, parse_constant=_reject_constant)
            except ValueError as e:
                raise WorldModelError(["not valid JSON: %s" % e], source=str(path)) from None
        return WorldModel.from_dict(doc, source=str(path))

    @staticmethod
    def from_dict(doc, source="world model"):
        """Validates a parsed World Model document; raises WorldModelError."""
        problems = _schema_problems(doc)
        if problems:
            raise WorldModelError(problems, source)
        nodes = [_node_from_dict(d) for d in doc["nodes"]]
        problems = _graph_problems(nodes, doc["nodes"])
        if problems:
            raise WorldModelError(problems, source)
        return WorldModel(
            doc["frame_id"],
            doc["version"],
            nodes,
            doc.get("description", ""),
            doc.get("history"),
        )

    def to_dict(self):
        doc = {"format": FORMAT_NAME, "version": self.version, "frame_id": self.frame_id}
        if self.description:
            doc["description"] = self.description
        if self.history:
            doc["history"] = copy.deepcopy(self.history)
        doc["nodes"] = [self.nodes[i].to_dict() for i in self._order]
        return doc

    def copy(self):
        return WorldModel.from_dict(self.to_dict())

    # ---- queries ------------------------------------------------------------------------------
    @property
    def root(self):
        return next(n for n in self.nodes.values() if n.parent is None)

    def ids(self):
        return list(self._order)

    def path_from_root(self, node_id):
        """Node ids from the root down to ``node_id`` (inclusive). KeyError if unknown."""
        path = []
        cur = self.nodes[node_id]
        while cur is not None:
            path.append(cur.id)
            cur = self.nodes[cur.parent] if cur.parent is not None else None
        return path[::-1]

    def ancestor_of_type(self, node_id, name):
        """The closest strict ancestor whose ``name`` (type) is ``name``, or None."""
        for nid in reversed(self.path_from_root(node_id)[:-1]):
            if self.nodes[nid].name == name:
                return self.nodes[nid]
        return None

    def world_transform(self, node_id):
        """4x4 transform node frame -> model frame: product of local transforms from the root."""
        if node_id not in self._tf_cache:
            tf = np.eye(4)
            for nid in self.path_from_root(node_id):
                tf = tf @ self.nodes[nid].local_transform()
            self._tf_cache[node_id] = tf
        return self._tf_cache[node_id].copy()

    def relative_transform(self, frame_id, node_id):
        """4x4 transform node frame -> ``frame_id`` node frame."""
        return rotations.invert_transform(self.world_transform(frame_id)) @ self.world_transform(node_id)

    def world_aabb(self, node_id):
        """Axis-aligned bounds of the node's bounding volume in the model frame, or None."""
        node = self.nodes[node_id]
        if not node.has_volume:
            return None
        corners = geometry.prism_corners(node.polyline, node.height)
        return Box.of_points(rotations.apply_transform(self.world_transform(node_id), corners))

    def aabb_in_frame(self, frame_id, node_id):
        """Bounds of a node's volume expressed in another node's frame (e.g. its rack level)."""
        node = self.nodes[node_id]
        corners = geometry.prism_corners(node.polyline, node.height)
        tf = self.relative_transform(frame_id, node_id)
        return Box.of_points(rotations.apply_transform(tf, corners))

    def volume(self, node_id):
        node = self.nodes[node_id]
        return geometry.prism_volume(node.polyline, node.height) if node.has_volume else 0.0

    def of_type(self, names):
        """Nodes whose type is in ``names``, in file order."""
        names = set(names)
        return [self.nodes[i] for i in self._order if self.nodes[i].name in names]

    def descendants(self, node_id):
        out = []
        for cid in self.nodes[node_id].children:
            out.append(cid)
            out.extend(self.descendants(cid))
        return out

    # ---- edits (used by update application; every edit keeps the graph valid) ------------------
    def remove_subtree(self, node_id):
        """Removes a node and everything below it. ValueError for the root."""
        node = self.nodes[node_id]
        if node.parent is None:
            raise ValueError("cannot remove the root node %r" % node_id)
        for nid in [node_id] + self.descendants(node_id):
            del self.nodes[nid]
            self._order.remove(nid)
        self.nodes[node.parent].children.remove(node_id)
        self._tf_cache.clear()

    def add_node(self, node):
        """Adds a leaf node under an existing parent. ValueError for a duplicate id."""
        if node.id in self.nodes:
            raise ValueError("duplicate node id %r" % node.id)
        if node.parent not in self.nodes:
            raise ValueError("unknown parent %r" % node.parent)
        self.nodes[node.id] = node
        self._order.append(node.id)
        self.nodes[node.parent].children.append(node.id)
        self._tf_cache.clear()

    def translate_in_world(self, node_id, delta):
        """Moves a node (and its subtree) by ``delta`` [m] expressed in the model frame."""
        node = self.nodes[node_id]
        parent_rot = np.eye(3) if node.parent is None else self.world_transform(node.parent)[:3, :3]
        local = parent_rot.T @ np.asarray(delta, dtype=float)
        self.set_origin(node_id, np.asarray(node.xyz) + local)

    def set_origin(self, node_id, xyz, rpy=None):
        node = self.nodes[node_id]
        node.xyz = tuple(float(v) for v in xyz)
        if rpy is not None:
            node.rpy = tuple(float(v) for v in rpy)
        self._tf_cache.clear()


def _reject_constant(name):
    raise ValueError("%s is not a number JSON allows" % name)


def _schema_problems(doc):
    validator = jsonschema.Draft7Validator(WORLD_MODEL_SCHEMA)
    problems = []
    for err in sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path)):
        where = "/".join(str(p) for p in err.absolute_path) or "(top level)"
        problems.append("%s: %s" % (where, err.message))
    return problems


def _node_from_dict(d):
    bv = d.get("boundingVolume")
    return Node(
        id=d["id"],
        name=d["name"],
        parent=d["parent"],
        xyz=tuple(float(v) for v in d["origin"]["xyz"]),
        rpy=tuple(float(v) for v in d["origin"]["rpy"]),
        polyline=None if bv is None else [[float(x), float(y)] for x, y in bv["polyline"]],
        height=0.0 if bv is None else float(bv["height"]),
        properties=copy.deepcopy(d.get("properties", {})),
        children=[],
    )


def _graph_problems(nodes, raw_nodes):
    problems = []
    by_id = {}
    for n in nodes:
        if n.id in by_id:
            problems.append("node %r: duplicate id" % n.id)
        by_id[n.id] = n
    for n in nodes:
        problems.extend("node %r: %s" % (n.id, p) for p in _node_problems(n))
    roots = [n.id for n in nodes if n.parent is None]
    if len(roots) != 1:
        problems.append("exactly one root node (parent null) required, found %s" % roots)
    for n in nodes:
        if n.parent is not None and n.parent not in by_id:
            problems.append("node %r: unknown parent %r" % (n.id, n.parent))
        elif n.parent is not None:
            by_id[n.parent].children.append(n.id)
    problems.extend(_cycle_problems(by_id))
    problems.extend(_children_problems(by_id, raw_nodes))
    return problems


def _node_problems(n):
    values = list(n.xyz) + list(n.rpy) + [n.height]
    out = []
    if not all(math.isfinite(v) for v in values):
        out.append("origin or height has a non-finite value (NaN or inf)")
    if n.polyline is not None:
        out.extend("boundingVolume: %s" % p for p in geometry.polyline_problems(n.polyline))
    return out


def _cycle_problems(by_id):
    """Nodes whose parent chain never reaches a root (they sit on, or hang below, a cycle)."""
    problems = []
    reported = set()
    for start in by_id:
        seen = []
        cur = start
        while cur is not None and cur in by_id and cur not in seen:
            seen.append(cur)
            cur = by_id[cur].parent
        if cur is not None and cur in seen:
            cycle = seen[seen.index(cur) :]
            key = frozenset(cycle)
            if key not in reported:
                reported.add(key)
                problems.append("parent cycle: %s" % " -> ".join(cycle + [cur]))
    return problems


def _children_problems(by_id, raw_nodes):
    problems = []
    for raw in raw_nodes:
        if "children" not in raw or raw["id"] not in by_id:
            continue
        declared = set(raw["children"])
        actual = set(by_id[raw["id"]].children)
        if declared != actual:
            problems.append(
                "node %r: children %s do not match the nodes naming it as parent %s"
                % (raw["id"], sorted(declared), sorted(actual))
            )
    return problems
