"""Several robots, one journal: which robot holds which change (ROS-free).

Each robot's detector compares *its own* map with the model, and reports nothing for a place it
never observed. So a robot's silence about a change is evidence only if that robot reported the
change before; the merge rules follow from that:

- A robot *holds* a change while its own (confirmed) cycles report it. Per robot, a Tracker of
  its holdings, each linked to the fleet track it supports (the journal's track, its ``track_id``)
  or to None (a *tombstone*: the robot still reports a change the fleet has resolved).
- A new detection of robot R that matches a live fleet track R does not hold (same matching rules
  as across cycles, or the same modelled object missing: two robots see different parts of one
  box, so their centres differ) makes R a holder and a source of it: a ``seen`` document, no new
  update.
- A detection matching nothing is a new fleet track: the ``detected`` document (the update).
- R *lets go* of a change when its cycles stop reporting it (for more than
  ``dedup_max_missed_cycles`` cycles): its map now agrees with the model there. The fleet track
  ends: ``cleared`` when R was its last holder (one robot: today's behaviour), else ``resolved``:
  R's look is the newest, the other holders' maps are older there (a robot's map keeps what it
  saw), so their holdings become tombstones and their stale reports raise no new update.
- A robot that never held a change does not touch it, and a robot that sends no cycles (killed,
  disconnected) keeps its holdings: nothing is lost or resolved by absence.

``plan`` decides without changing state; ``commit`` applies a plan after the journal write.
"""

import itertools
from dataclasses import dataclass, field

from .confirmation import Confirmer
from .tracking import Track, Tracker


@dataclass
class FleetPlan:
    robot: str
    #: detection index -> the robot's holding it continues (robot track id)
    held: dict = field(default_factory=dict)
    #: detection index -> fleet track id the robot joins as a new holder
    joins: dict = field(default_factory=dict)
    #: detection indices that start new fleet tracks
    new: list = field(default_factory=list)
    #: fleet track id -> "cleared" | "resolved": fleet tracks this cycle ends
    ends: dict = field(default_factory=dict)
    #: robot track ids the robot lets go of
    let_go: list = field(default_factory=list)


class RobotView:
    """One robot's confirmation candidates and holdings."""

    def __init__(self, config):
        self.confirmer = Confirmer(config)
        self.holdings = Tracker(config)
        self.link = {}  # robot track id -> fleet track id, or None (tombstone)
        self._ids = itertools.count(1)

    def seed(self, detection, stamp_s, fleet_tid):
        """A holding restored from the journal (confirmed; a restart must not end it)."""
        self.confirmer.seed(detection, stamp_s)
        rid = next(self._ids)
        self.holdings.tracks[rid] = Track(rid, detection, stamp_s, stamp_s)
        self.link[rid] = fleet_tid

    def holds(self, fleet_tid):
        return fleet_tid in self.link.values()


class Fleet:
    """The robots' views over the fleet tracks (``tracks``: the bridge tracker's dict, shared)."""

    def __init__(self, config, tracks):
        self.config = config
        self.tracks = tracks  # fleet track id -> Track (with sources, holders)
        self.views = {}

    def view(self, robot):
        if robot not in self.views:
            self.views[robot] = RobotView(self.config)
        return self.views[robot]

    def plan(self, robot, dets, object_of=lambda det: None):
        """Matches one robot's confirmed detections of a cycle. No state changes.

        ``object_of(det)``: the modelled object a missing detection is attributed to, or None.
        """
        view = self.view(robot)
        plan = FleetPlan(robot)
        plan.held, unmatched, plan.let_go = view.holdings.match(dets)
        others = Tracker(self.config)
        others.tracks = {
            tid: t for tid, t in self.tracks.items() if not view.holds(tid)
        }
        sub = [dets[i] for i in unmatched]
        joins, new, _ = others.match(sub)
        plan.joins = {unmatched[j]: tid for j, tid in joins.items()}
        by_object = {
            (t.detection.kind, t.attribution.get("object_id")): tid
            for tid, t in sorted(others.tracks.items())
            if t.attribution.get("type") == "object_missing"
        }
        for j in new:
            key = (sub[j].kind, object_of(sub[j]))
            tid = by_object.get(key) if key[1] is not None else None
            if tid is not None and tid not in plan.joins.values():
                plan.joins[unmatched[j]] = tid
            else:
                plan.new.append(unmatched[j])
        for rid in plan.let_go:
            tid = view.link.get(rid)
            if tid is None or tid not in self.tracks:
                continue  # a tombstone ends silently
            rest = self.tracks[tid].holders - {robot}
            plan.ends[tid] = "resolved" if rest else "cleared"
        return plan

    def commit(self, plan, stamp_s, dets, new_tracks):
        """Applies a plan; ``new_tracks`` are the fleet Tracks of ``plan.new`` (ids from the
        journal)."""
        view = self.view(plan.robot)
        fresh = []
        links = {}
        for i, tid in sorted(plan.joins.items()):
            fresh.append((i, tid))
        for i, t in zip(plan.new, new_tracks):
            fresh.append((i, t.track_id))
            t.sources = [plan.robot]
            t.holders = {plan.robot}
            self.tracks[t.track_id] = t
        robot_tracks = []
        for i, tid in fresh:
            rid = next(view._ids)
            robot_tracks.append(Track(rid, dets[i], stamp_s, stamp_s))
            links[rid] = tid
        view.holdings.commit(stamp_s, dets, plan.held, robot_tracks, plan.let_go)
        for rid in plan.let_go:
            view.link.pop(rid, None)
        view.link.update(links)
        for i, rid in plan.held.items():
            self._seen(view.link.get(rid), dets[i], stamp_s)
        for i, tid in plan.joins.items():
            t = self.tracks[tid]
            t.holders.add(plan.robot)
            if plan.robot not in t.sources:
                t.sources.append(plan.robot)
            self._seen(tid, dets[i], stamp_s)
        for tid in plan.ends:
            self.end(tid)

    def end(self, tid):
        """Ends a fleet track; the robots still holding it keep a tombstone."""
        self.tracks.pop(tid, None)
        for v in self.views.values():
            for rid, linked in v.link.items():
                if linked == tid:
                    v.link[rid] = None

    def _seen(self, tid, det, stamp_s):
        t = self.tracks.get(tid) if tid is not None else None
        if t is None:
            return
        t.detection = det
        t.last_seen = stamp_s
        t.cycles_seen += 1
