"""Naming the World Model objects an inconsistency concerns.

- missing over a modelled object           -> ``object_missing``  ("object X missing")
- exceeding inside a container's free space -> ``unknown_object`` ("unknown object at ... on
  rack R level L")
- a missing (named object) and an exceeding of similar extent close together -> both become
  ``object_moved`` ("object X moved by (dx, dy, dz)"), each pointing at the other's document.

Attributions are plain dicts (they go into the JSON documents as they are).
"""

import dataclasses
import math

from .regions import describe_container
from .detections import EXCEEDING, MISSING


class Attributor:
    """Attributes detections to the objects of one World Model (``model`` may be None)."""

    def __init__(self, model, config):
        self.model = model
        self.config = config

    def attribute(self, det, frame_id):
        """Attribution dict of one detection, without the moved pairing (see pair_moved)."""
        if self.model is None:
            return _unattributed(det, "no World Model loaded")
        if frame_id != self.model.frame_id:
            return _unattributed(
                det,
                "inconsistency frame %r is not the World Model frame %r"
                % (frame_id, self.model.frame_id),
            )
        if det.kind == MISSING:
            return self._missing(det)
        return self._exceeding(det)

    def _missing(self, det):
        obj, fraction = self._object_under(det)
        if obj is None:
            out = _unattributed(
                det,
                "no modelled object covers %.0f %% of it" % (100 * self.config.min_overlap_fraction),
            )
            container = self._container_at(det.center)
            if container is not None:
                out.update(self._container_fields(container.id))
                out["text"] = _unattributed_text(det, out["where"], out["reason"])
            return out
        out = {
            "type": "object_missing",
            "object_id": obj.id,
            "object_type": obj.name,
            "overlap_fraction": round(fraction, 3),
        }
        out.update(self._container_fields(obj.parent))
        where = out.get("where", "")
        out["text"] = "object %s missing (%s%s)" % (obj.id, obj.name, " " + where if where else "")
        return out

    def split_over_objects(self, det, frame_id):
        """A missing detection over several modelled objects as one detection per object.

        Each object counts when the detection's bounds cover at least min_overlap_fraction of
        the object's (grown) box: boxes that touch and were taken away together arrive as one
        cluster, and each of them is missing. The pieces keep the detection's kind and take the
        part of its bounds inside their object, with a share of its volume and cells in
        proportion. Anything else (exceeding, one object or none, no model) is returned as is.
        """
        if det.kind != MISSING or self.model is None or frame_id != self.model.frame_id:
            return [det]
        parts = []
        for node in self.model.of_type(self.config.object_types):
            if not node.has_volume:
                continue
            box = self.model.world_aabb(node.id).grown(self.config.attribution_tolerance_m)
            # A detection's bounds may be flat (one cell layer); intersection() then gives None.
            inter = box.intersection(det)
            if inter is not None and inter.volume_m3 / box.volume_m3 >= self.config.min_overlap_fraction:
                parts.append(inter)
        if len(parts) < 2:
            return [det]
        total = sum(p.volume_m3 for p in parts)
        out = []
        for part in parts:
            share = part.volume_m3 / total
            out.append(dataclasses.replace(
                det, center=part.center, min=part.min, max=part.max,
                volume_m3=det.volume_m3 * share, cell_count=max(1, round(det.cell_count * share))))
        return out

    def _object_under(self, det):
        """(object node, overlap fraction) best covering the detection, or (None, 0)."""
        if det.region_id in self.model.nodes:
            node = self.model.nodes[det.region_id]
            if node.name in self.config.object_types:
                return node, 1.0  # regions generated from the model use object ids as keys
        best, best_fraction = None, 0.0
        for node in self.model.of_type(self.config.object_types):
            if not node.has_volume:
                continue
            box = self.model.world_aabb(node.id).grown(self.config.attribution_tolerance_m)
            fraction = _covered_fraction(det, box)
            if fraction > best_fraction:
                best, best_fraction = node, fraction
        if best_fraction < self.config.min_overlap_fraction:
            return None, 0.0
        return best, best_fraction

    def _exceeding(self, det):
        container = self._container_at(det.center)
        where = "at %s" % fmt_vec(det.center)
        out = {"type": "unknown_object"}
        if container is not None:
            out.update(self._container_fields(container.id))
            where += " " + out["where"]
        out["text"] = "unknown object %s" % where
        return out

    def _container_at(self, point):
        """The smallest container whose (grown) box holds the point, or None."""
        best, best_volume = None, math.inf
        for node in self.model.of_type(self.config.container_types):
            if not node.has_volume:
                continue
            box = self.model.world_aabb(node.id)
            if (
                box.contains(point, self.config.attribution_tolerance_m)
                and box.volume_m3 < best_volume
            ):
                best, best_volume = node, box.volume_m3
        return best

    def _container_fields(self, container_id):
        if container_id is None or container_id not in self.model.nodes:
            return {}
        node = self.model.nodes[container_id]
        out = {"container_id": node.id, "container_type": node.name}
        rack = self.model.ancestor_of_type(node.id, "rack")
        if rack is not None:
            out["rack_id"] = rack.id
        if "level" in node.properties:
            out["level"] = node.properties["level"]
        out["where"] = describe_container(self.model, node.id)
        return out

    def pair_moved(self, missing, exceeding):
        """Greedy nearest pairing of missing and exceeding candidates into moved objects.

        ``missing`` / ``exceeding``: lists of (key, detection, attribution). Only missing entries
        attributed to an object take part. Returns a list of (missing_key, exceeding_key,
        displacement) with displacement = exceeding centre - missing centre [m].
        """
        pairs = []
        for mk, mdet, matt in missing:
            if matt.get("type") not in ("object_missing", "object_moved"):
                continue
            for ek, edet, _ in exceeding:
                d = _distance(mdet.center, edet.center)
                if d <= self.config.moved_max_distance_m and _similar(
                    mdet.extent_volume_m3, edet.extent_volume_m3, self.config.moved_volume_ratio_max
                ):
                    pairs.append((d, mk, ek, mdet, edet))
        pairs.sort(key=lambda p: p[0])
        used_m, used_e, out = set(), set(), []
        for d, mk, ek, mdet, edet in pairs:
            if mk in used_m or ek in used_e:
                continue
            used_m.add(mk)
            used_e.add(ek)
            out.append((mk, ek, [e - m for m, e in zip(mdet.center, edet.center)]))
        return out


def moved_attribution(base, displacement, role, paired_seq):
    """The ``object_moved`` attribution for one side of a pair (base: the missing side's)."""
    out = {k: v for k, v in base.items() if k not in ("type", "text", "overlap_fraction")}
    out.update(
        {
            "type": "object_moved",
            "role": role,
            "displacement": [round(v, 4) for v in displacement],
            "distance_m": round(math.sqrt(sum(v * v for v in displacement)), 4),
            "paired_seq": paired_seq,
        }
    )
    out["text"] = "object %s moved by %s" % (base["object_id"], fmt_vec(displacement))
    return out


def fmt_vec(v):
    return "(%s) m" % ", ".join("%.2f" % x for x in v)


def _unattributed(det, reason):
    """An inconsistency no object explains; its text still names its kind and place."""
    return {"type": "unattributed", "reason": reason, "text": _unattributed_text(det, "", reason)}


def _unattributed_text(det, where, reason):
    return "%s space at %s%s: %s" % (det.kind, fmt_vec(det.center), " " + where if where else "", reason)


def _covered_fraction(det, box):
    """Fraction of the detection's bounds inside ``box`` (centre test for flat bounds)."""
    if det.extent_volume_m3 <= 0:
        return 1.0 if box.contains(det.center) else 0.0
    return box.overlap_volume_m3(det) / det.extent_volume_m3


def _similar(a, b, ratio_max):
    if a <= 0 or b <= 0:
        return False
    return max(a, b) / min(a, b) <= ratio_max


def _distance(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


__all__ = ["Attributor", "moved_attribution", "fmt_vec", "EXCEEDING", "MISSING"]
