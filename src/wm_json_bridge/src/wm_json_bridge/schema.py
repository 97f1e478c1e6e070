"""JSON Schema of the World Model file (SPEC §5, dissertation §4.1 Table 3).

The structural rules live here as a JSON Schema (draft-07) so the Logistic Planner side can
validate the same files with any JSON Schema tool; ``schema/world_model.schema.json`` is this
dict written out (a test keeps them equal). The rules a schema cannot express (ids unique, parents
exist, no cycles, polylines closed and simple, numbers finite) are checked in ``model.py``.
"""

#: Identifier pattern of node ids; equal to the region-key pattern of the shared regions YAML so an
#: object id can be used as a region key unchanged.
ID_PATTERN = "^[A-Za-z0-9_]+$"

FORMAT_NAME = "stamina_world_model"

_VEC3 = {
    "type": "array",
    "items": {"type": "number"},
    "minItems": 3,
    "maxItems": 3,
}

_POINT2 = {
    "type": "array",
    "items": {"type": "number"},
    "minItems": 2,
    "maxItems": 2,
}

_NODE = {
    "type": "object",
    "required": ["id", "name", "parent", "origin"],
    "additionalProperties": False,
    "properties": {
        "id": {"type": "string", "pattern": ID_PATTERN, "description": "unique object id"},
        "name": {
            "type": "string",
            "minLength": 1,
            "description": "object type: world, aisle, rack, rack_level, floor_area, box, "
            "pallet, part, robot, person, obstacle, unknown_object, ...",
        },
        "parent": {
            "type": ["string", "null"],
            "description": "id of the parent node; null only for the root",
        },
        "children": {
            "type": "array",
            "items": {"type": "string"},
            "uniqueItems": True,
            "description": "ids of the child nodes; when present must equal the nodes naming "
            "this one as parent",
        },
        "origin": {
            "type": "object",
            "required": ["xyz", "rpy"],
            "additionalProperties": False,
            "properties": {
                "xyz": dict(_VEC3, description="position in the parent frame [m]"),
                "rpy": dict(
                    _VEC3,
                    description="fixed-axis roll, pitch, yaw relative to the parent frame [rad] "
                    "(REP 103: R = Rz(yaw) Ry(pitch) Rx(roll))",
                ),
            },
        },
        "boundingVolume": {
            "type": ["object", "null"],
            "required": ["polyline", "height"],
            "additionalProperties": False,
            "description": "closed 2D polyline in the local x-y plane, extruded by height along "
            "local z, centred on the origin (z in [-height/2, +height/2])",
            "properties": {
                "polyline": {
                    "type": "array",
                    "items": _POINT2,
                    "minItems": 4,
                    "description": "[[x, y], ...] [m]; the last point repeats the first",
                },
                "height": {"type": "number", "exclusiveMinimum": 0, "description": "[m]"},
            },
        },
        "properties": {
            "type": "object",
            "description": "free-form attributes (catalogue model, level index, label, ...)",
        },
    },
}

WORLD_MODEL_SCHEMA = {
    "$schema": "http://json-schema.org/draft-07/schema#",
    "$id": "https://example.com/stamina/world_model.schema.json",
    "title": "STAMINA logistic World Model",
    "type": "object",
    "required": ["format", "version", "frame_id", "nodes"],
    "additionalProperties": False,
    "properties": {
        "format": {"const": FORMAT_NAME},
        "version": {
            "type": "integer",
            "minimum": 0,
            "description": "model version, incremented by every applied update",
        },
        "frame_id": {"type": "string", "minLength": 1, "description": "fixed frame of the root"},
        "description": {"type": "string"},
        "history": {
            "type": "array",
            "description": "applied update records (newest last), written by the bridge",
            "items": {"type": "object"},
        },
        "nodes": {"type": "array", "minItems": 1, "items": _NODE},
    },
}
