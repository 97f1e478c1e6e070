"""Confirmation before the first report: no World Model update for a one-cycle flicker.

A live detector compares a growing map, and the map passes through states that disagree with the
model for a moment (a surface seen only at a grazing angle, a person walking by). A *candidate* is
one inconsistency followed across cycles with the tracker's own matching rules; its detections
reach the bridge's tracker (and so the journal) only once it has been seen in
``report_min_cycles`` consecutive cycles spanning at least ``report_min_age_s`` of stamp time.
After that every detection of it passes, so the tracker sees an unbroken track; when it goes away
the candidate ends, and the tracker clears the track as before.

``report_ungrown_min_cycles`` (0 = off; ignored when ``report_min_cycles`` is 1): a candidate
whose cluster has not grown since its first cycle needs this many cycles instead. Why: a real
object stays in view, so each new frame adds cells to its cluster; a person walking into the edge
of the view is one glimpse whose cells the map keeps unchanged (nothing sees them again) until a
later ray carves them free. Growth is a strict increase of the summed cell volume over the
previous cycle (pruning merges leaves, it keeps the volume).

``report_growing_min_cycles`` (0 = off; ignored when ``report_min_cycles`` is 1): a candidate
whose cluster grew at every cycle after its first needs only this many (at least 2). Why: the
confirmation is evidence accumulated over views, and a cluster that gains cells at each cycle
gets new evidence from each view, while a fixed count waits for cycles that add nothing. On the
live pass a box coming into view grows at each of its first cycles (bench/results/live.md).
"""

import itertools

from .tracking import Track, Tracker


class Confirmer:
    """Holds the candidates; ``filter`` is the one entry point per cycle."""

    def __init__(self, config):
        self.config = config
        self._tracker = Tracker(config)
        self._ids = itertools.count(1)
        self._confirmed = set()
        self._grown = set()  # candidates whose cluster grew in some cycle after their first
        self._stalled = set()  # candidates whose cluster did not grow in some cycle after their first

    def seed(self, detection, stamp_s):
        """A track restored from the journal counts as confirmed (a restart must not clear it)."""
        tid = next(self._ids)
        self._tracker.tracks[tid] = Track(tid, detection, stamp_s, stamp_s)
        self._confirmed.add(tid)

    def filter(self, stamp_s, detections):
        """Returns the detections of confirmed candidates (order kept) and updates the candidates."""
        matches, unmatched, ending = self._tracker.match(detections)
        new_tracks = []
        for i in unmatched:
            tid = next(self._ids)
            matches[i] = tid
            new_tracks.append(Track(tid, detections[i], stamp_s, stamp_s))
        old = {i: tid for i, tid in matches.items() if tid in self._tracker.tracks}
        for i, tid in old.items():
            if detections[i].volume_m3 > self._tracker.tracks[tid].detection.volume_m3:
                self._grown.add(tid)
            else:
                self._stalled.add(tid)
        self._tracker.commit(stamp_s, detections, old, new_tracks, ending)
        self._confirmed.difference_update(ending)
        self._grown.difference_update(ending)
        self._stalled.difference_update(ending)
        passed = []
        for i, det in enumerate(detections):
            tid = matches[i]
            if tid not in self._confirmed and self._ready(self._tracker.tracks[tid]):
                self._confirmed.add(tid)
            if tid in self._confirmed:
                passed.append(det)
        return passed

    def _ready(self, track):
        min_cycles = self.config.report_min_cycles
        # report_min_cycles 1 is "report at once" (a finished map gives one cycle): nothing grows.
        if min_cycles > 1 and track.track_id not in self._grown:
            min_cycles = max(min_cycles, self.config.report_ungrown_min_cycles)
        elif min_cycles > 1 and self.config.report_growing_min_cycles and track.track_id not in self._stalled:
            min_cycles = min(min_cycles, self.config.report_growing_min_cycles)
        return (
            track.cycles_seen >= min_cycles
            and track.last_seen - track.first_seen >= self.config.report_min_age_s
        )
