"""Confirmation before the first report: no World Model update for a one-cycle flicker.

A live detector compares a growing map, and the map passes through states that disagree with the
model for a moment (a surface seen only at a grazing angle, a person walking by). A *candidate* is
one inconsistency followed across cycles with the tracker's own matching rules; its detections
reach the bridge's tracker (and so the journal) only once it has been seen in
``report_min_cycles`` consecutive cycles spanning at least ``report_min_age_s`` of stamp time.
After that every detection of it passes, so the tracker sees an unbroken track; when it goes away
the candidate ends, and the tracker clears the track as before.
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
        self._tracker.commit(stamp_s, detections, old, new_tracks, ending)
        self._confirmed.difference_update(ending)
        passed = []
        for i, det in enumerate(detections):
            tid = matches[i]
            if tid not in self._confirmed and self._ready(self._tracker.tracks[tid]):
                self._confirmed.add(tid)
            if tid in self._confirmed:
                passed.append(det)
        return passed

    def _ready(self, track):
        return (
            track.cycles_seen >= self.config.report_min_cycles
            and track.last_seen - track.first_seen >= self.config.report_min_age_s
        )
