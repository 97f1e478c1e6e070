"""Deduplication across detection cycles.

The detector reports the same inconsistency every cycle while it lasts. A *track* is one such
inconsistency: it is reported once ("detected") when it first appears, followed silently while
consecutive cycles keep reporting it (first/last seen, cycle count), and reported again
("cleared") when it has been absent for more than ``dedup_max_missed_cycles`` cycles.

Two detections are the same inconsistency when the kind agrees, the region ids agree (when both
name one), the centres are within ``dedup_distance_m`` and the volumes within a factor of
``dedup_volume_ratio_max``, or, whatever the volumes, the bounds of one hold the other's (an
object coming into view: its cluster can gain more than that factor between two live cycles and
still be the same place seen more). Matching is greedy, nearest first, one detection per track.
"""

import math
from dataclasses import dataclass, field


@dataclass
class Track:
    track_id: int  # seq of the "detected" document
    detection: object  # latest Detection
    first_seen: float  # [s]
    last_seen: float  # [s]
    attribution: dict = field(default_factory=dict)
    cycles_seen: int = 1
    missed: int = 0
    applied: bool = False
    #: Fleet tracks (fleet.py): robots that reported it, in order, and those reporting it now.
    sources: list = field(default_factory=list)
    holders: set = field(default_factory=set)


class Tracker:
    def __init__(self, config):
        self.config = config
        self.tracks = {}  # track_id -> Track

    def match(self, detections):
        """Matches a cycle's detections to the live tracks, without changing any state.

        Returns (matches: {detection index: track_id}, unmatched detection indices,
        track ids that would end if this cycle is committed).
        """
        candidates = []
        for i, det in enumerate(detections):
            for tid, track in self.tracks.items():
                d = self._distance_if_same(det, track.detection)
                if d is not None:
                    candidates.append((d, i, tid))
        candidates.sort(key=lambda c: (c[0], c[1], c[2]))
        matches, used = {}, set()
        for _, i, tid in candidates:
            if i in matches or tid in used:
                continue
            matches[i] = tid
            used.add(tid)
        unmatched = [i for i in range(len(detections)) if i not in matches]
        ending = [
            tid
            for tid, t in sorted(self.tracks.items())
            if tid not in used and t.missed + 1 > self.config.dedup_max_missed_cycles
        ]
        return matches, unmatched, ending

    def commit(self, stamp_s, detections, matches, new_tracks, ending):
        """Applies a matched cycle: updates matched tracks, adds new ones, ages or ends the rest."""
        matched_ids = set(matches.values())
        for i, tid in matches.items():
            t = self.tracks[tid]
            t.detection = detections[i]
            t.last_seen = stamp_s
            t.cycles_seen += 1
            t.missed = 0
        for tid in list(self.tracks):
            if tid not in matched_ids:
                self.tracks[tid].missed += 1
        for tid in ending:
            self.tracks.pop(tid, None)
        for t in new_tracks:
            self.tracks[t.track_id] = t

    def _distance_if_same(self, a, b):
        if a.kind != b.kind:
            return None
        if a.region_id and b.region_id and a.region_id != b.region_id:
            return None
        d = math.sqrt(sum((x - y) ** 2 for x, y in zip(a.center, b.center)))
        if d > self.config.dedup_distance_m:
            return None
        va, vb = a.volume_m3, b.volume_m3
        if va > 0 and vb > 0 and max(va, vb) / min(va, vb) > self.config.dedup_volume_ratio_max:
            if not (_holds(a, b) or _holds(b, a)):
                return None
        return d


def _holds(outer, inner, eps_m=1e-6):
    """True if inner's bounds lie inside outer's."""
    return all(
        outer.min[k] - eps_m <= inner.min[k] and inner.max[k] <= outer.max[k] + eps_m for k in range(3)
    )
