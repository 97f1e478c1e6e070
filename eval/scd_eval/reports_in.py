"""Reading the tools' outputs: detect's JSON, the prototype's summary, an octree's resolution."""
import json

from .geometry import EXCEEDING, MISSING, Detection

_KIND_NAMES = {"exceeding": EXCEEDING, "missing": MISSING, "0": EXCEEDING, "1": MISSING}


class OutputError(ValueError):
    """A tool output that cannot be read; the message names the file and the entry."""


def _xyz(value, where):
    """[x, y, z] from a list or an {x, y, z} mapping."""
    if isinstance(value, dict):
        value = [value.get("x"), value.get("y"), value.get("z")]
    try:
        out = tuple(float(v) for v in value)
    except (TypeError, ValueError) as e:
        raise OutputError(f"{where}: expected 3 numbers, got {value!r}") from e
    if len(out) != 3:
        raise OutputError(f"{where}: expected 3 numbers, got {value!r}")
    return out


def _kind(value, where):
    kind = _KIND_NAMES.get(str(value).lower())
    if kind is None:
        raise OutputError(f"{where}: unknown kind {value!r}")
    return kind


def detection_from_dict(d, where="detection"):
    """Detection from one inconsistency entry of detect's JSON (msg field names)."""
    if not isinstance(d, dict):
        raise OutputError(f"{where}: not a mapping")
    bounds = d.get("bounds", d)
    try:
        return Detection(
            _kind(d["kind"], where), _xyz(d["center"], where + ".center"),
            _xyz(bounds["min"], where + ".min"), _xyz(bounds["max"], where + ".max"),
            float(d.get("volume_m3", d.get("volume", 0.0))),
            int(d.get("cells", d.get("cell_count", 0))))
    except KeyError as e:
        raise OutputError(f"{where}: missing key {e}") from e


def load_detections(path):
    """[Detection] from detect's --json report (format spatial_change_detection/detect/1:
    {"clusters": [{"kind", "center", "volume", "min", "max", "cells", ...}]})."""
    with open(path) as f:
        doc = json.load(f)
    items = doc.get("clusters") if isinstance(doc, dict) else None
    if not isinstance(items, list):
        raise OutputError(f"{path}: no 'clusters' list")
    return [detection_from_dict(d, f"{path}: clusters[{i}]") for i, d in enumerate(items)]


def load_prototype(path):
    """[Detection] (all exceeding) from pcd_change_detector's summary JSON."""
    with open(path) as f:
        doc = json.load(f)
    out = []
    for i, c in enumerate(doc.get("clusters", [])):
        where = f"{path}: clusters[{i}]"
        out.append(Detection(EXCEEDING, _xyz(c["center"], where), _xyz(c["min"], where),
                             _xyz(c["max"], where), float(c.get("box_volume_m3", 0.0)),
                             int(c.get("points", 0))))
    return out


def octree_resolution(path):
    """Leaf size [m] from an OctoMap .ot/.bt header ('res <value>' line)."""
    with open(path, "rb") as f:
        for _ in range(20):
            line = f.readline()
            if not line:
                break
            if line.startswith(b"res "):
                return float(line.split()[1])
            if line.startswith(b"data"):
                break
    raise OutputError(f"{path}: no 'res' line in the octree header")
