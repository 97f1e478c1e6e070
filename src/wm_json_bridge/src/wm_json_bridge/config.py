"""Parameters of the bridge (one dataclass; the node copies rosparams into it in one place)."""

import math
import re
from dataclasses import dataclass, field, fields


@dataclass
class BridgeConfig:
    """Bridge parameters. Lengths [m]; ratios are plain factors (>= 1)."""

    #: World Model JSON file; "" runs without a model (documents carry no attribution).
    model_path: str = ""
    #: Journal file (JSON Lines); "~" is expanded.
    journal_path: str = "~/.ros/wm_json_bridge/updates.jsonl"
    #: Robot named as the source of every document (one robot: ``robots`` empty).
    robot_id: str = "robot_1"
    #: Fleet: robot ids (namespaces) whose inconsistencies one bridge merges (fleet.py); each is
    #: subscribed on ``robot_topic`` with ``{robot}`` replaced. [] = one robot on the node's
    #: ``inconsistencies`` topic, named ``robot_id``.
    robots: list = field(default_factory=list)
    #: Inconsistency topic of each robot of ``robots``.
    robot_topic: str = "/{robot}/detector/inconsistencies"
    #: Node types that are objects (an occupied volume that can go missing or move).
    object_types: list = field(default_factory=lambda: ["box", "pallet"])
    #: Node types that hold objects (their free space is where unknown objects show up).
    container_types: list = field(default_factory=lambda: ["rack_level", "floor_area"])
    #: Model boxes are grown by this much when matching inconsistencies to them: cell bounds are
    #: quantised to the octree resolution and surfaces straddle box faces [m].
    attribution_tolerance_m: float = 0.05
    #: A missing inconsistency names an object when at least this fraction of its bounds lies in
    #: the object's (grown) box (0..1].
    min_overlap_fraction: float = 0.3
    #: A missing and an exceeding inconsistency farther apart than this are not a "moved" pair [m].
    moved_max_distance_m: float = 1.0
    #: ... nor when their bounds' volumes differ by more than this factor (bounds, not cell
    #: volume: an octree only holds a box's visible surfaces, a region holds the whole box).
    moved_volume_ratio_max: float = 3.0
    #: Exceedings whose bounds are this close on every axis (or overlap) are one object [m];
    #: 0 disables. Regions mode: the detector reports each free region's cells apart, and adjacent
    #: free regions are 2 x the region margin apart. Octree mode: a box seen piecewise arrives as
    #: clusters cut apart by cells the comparison leaves out (the tolerance ring around a rack post
    #: in front of it, a band not seen yet): overlapping bounds, or a voxel or two apart.
    merge_exceeding_gap_m: float = 0.05
    #: An inconsistency in this cycle is the same as one of the previous cycle (not re-reported)
    #: when the kind and region agree and the centres are within this distance [m] ...
    dedup_distance_m: float = 0.15
    #: ... and the volumes differ by at most this factor.
    dedup_volume_ratio_max: float = 4.0
    #: Cycles an inconsistency may be absent before it counts as gone ("cleared" document).
    dedup_max_missed_cycles: int = 0
    #: No update until an inconsistency was seen in this many consecutive cycles (1 = report at
    #: once): a live detector's growing map disagrees with the model for a cycle or two.
    report_min_cycles: int = 3
    #: ... and over at least this much stamp time between its first and latest cycle [s].
    report_min_age_s: float = 0.0
    #: ... and in at least this many when its cluster never grew after its first cycle (a glimpse
    #: the map keeps unchanged, like a person walking into the view; confirmation.py); 0 = off,
    #: and off when report_min_cycles is 1. 10: the live bench's walking person needed 6 and 7
    #: (2 runs).
    report_ungrown_min_cycles: int = 10
    #: ... and only this many (>= 2; 0 = off; off when report_min_cycles is 1) when its cluster
    #: grew at every cycle after its first: each new view added cells where the model says free,
    #: which a flicker (one glimpse the map keeps unchanged) does not do (confirmation.py).
    report_growing_min_cycles: int = 2
    #: Apply confirmed updates to the World Model and write each new version to a file.
    apply_updates: bool = False
    #: An update is confirmed once its inconsistency was seen in this many cycles.
    confirm_cycles: int = 3
    #: Directory of the World Model version files; "" = "models" next to the journal.
    versions_dir: str = ""

    def validate(self):
        """Raises ValueError naming the first bad parameter."""
        _check(bool(self.journal_path), "journal_path must not be empty")
        _check(bool(self.robot_id), "robot_id must not be empty")
        for robot in self.robots:
            _check(
                bool(_ROBOT_ID.match(robot)),
                "robots: %r is not a robot id ([A-Za-z0-9_]+, a namespace)" % robot,
            )
        _check(len(set(self.robots)) == len(self.robots), "robots: an id is given twice")
        _check(
            not self.robots or "{robot}" in self.robot_topic,
            "robot_topic must contain {robot}, got %r" % self.robot_topic,
        )
        for name in (
            "attribution_tolerance_m",
            "merge_exceeding_gap_m",
            "dedup_distance_m",
            "moved_max_distance_m",
        ):
            v = getattr(self, name)
            _check(math.isfinite(v) and v >= 0, "%s must be finite and >= 0, got %r" % (name, v))
        _check(
            0 < self.min_overlap_fraction <= 1,
            "min_overlap_fraction must be in (0, 1], got %r" % self.min_overlap_fraction,
        )
        for name in ("moved_volume_ratio_max", "dedup_volume_ratio_max"):
            v = getattr(self, name)
            _check(math.isfinite(v) and v >= 1, "%s must be >= 1, got %r" % (name, v))
        _check(self.dedup_max_missed_cycles >= 0, "dedup_max_missed_cycles must be >= 0")
        _check(self.confirm_cycles >= 1, "confirm_cycles must be >= 1")
        _check(self.report_min_cycles >= 1, "report_min_cycles must be >= 1")
        _check(self.report_ungrown_min_cycles >= 0, "report_ungrown_min_cycles must be >= 0")
        _check(
            self.report_growing_min_cycles == 0 or self.report_growing_min_cycles >= 2,
            "report_growing_min_cycles must be 0 (off) or >= 2 (growth needs two cycles), got %r"
            % self.report_growing_min_cycles,
        )
        _check(
            math.isfinite(self.report_min_age_s) and self.report_min_age_s >= 0,
            "report_min_age_s must be finite and >= 0, got %r" % self.report_min_age_s,
        )
        _check(
            not set(self.object_types) & set(self.container_types),
            "a node type cannot be both in object_types and container_types",
        )
        _check(
            not self.apply_updates or bool(self.model_path),
            "apply_updates needs model_path",
        )

    @staticmethod
    def keys():
        return [f.name for f in fields(BridgeConfig)]

    @staticmethod
    def from_dict(values):
        """Config from a dict (e.g. rosparams); unknown keys raise ValueError. Not validated."""
        unknown = set(values) - set(BridgeConfig.keys())
        if unknown:
            raise ValueError("unknown bridge parameter(s): %s" % ", ".join(sorted(unknown)))
        cfg = BridgeConfig()
        for key, value in values.items():
            default = getattr(cfg, key)
            setattr(cfg, key, _coerce(key, value, default))
        return cfg


def _coerce(key, value, default):
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ValueError("%s must be true or false, got %r" % (key, value))
        return value
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError("%s must be an integer, got %r" % (key, value))
        return value
    if isinstance(default, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError("%s must be a number, got %r" % (key, value))
        return float(value)
    if isinstance(default, list):
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise ValueError("%s must be a list of strings, got %r" % (key, value))
        return list(value)
    if not isinstance(value, str):
        raise ValueError("%s must be a string, got %r" % (key, value))
    return value


_ROBOT_ID = re.compile(r"^[A-Za-z0-9_]+$")


def _check(ok, message):
    if not ok:
        raise ValueError(message)
