"""The bridge core (ROS-free): detection cycles in, journaled World Model update documents out.

Per cycle: drop unusable detections, match the rest to live tracks (dedup), attribute the new
ones to World Model objects, pair missing/exceeding into moves, build one document per new
inconsistency and one per inconsistency that went away, append them all to the journal (fsync),
then commit the tracker state, then (optionally) apply confirmed updates to a new model version.
State changes only after the journal write, so a crash at any point re-creates the same state
from the journal on restart and no document is lost or written twice.
"""

import datetime
import os

from . import versions
from .attribution import Attributor, moved_attribution
from .detections import EXCEEDING, MISSING, Detection, merge_groups, merge_touching
from .fleet import Fleet
from .journal import Journal
from .model import WorldModel
from .tracking import Track, Tracker

DOC_INCONSISTENCY = "inconsistency"
DOC_MODEL_VERSION = "model_version"


class Bridge:
    """Owns the journal, the tracker and the current World Model.

    Raises (constructor) ValueError for a bad config, WorldModelError for an invalid model,
    JournalError for a journal corrupt before its last line, OSError on I/O errors.
    """

    def __init__(self, config):
        config.validate()
        self.config = config
        self.journal = Journal(config.journal_path)
        self.model, self.model_path = self._load_model()
        self.attributor = Attributor(self.model, config)
        self.tracker = Tracker(config)
        #: Per robot: confirmation and holdings; the fleet tracks are self.tracker.tracks.
        self.fleet = Fleet(config, self.tracker.tracks)
        self._restore_tracks()
        #: Documents written while starting (a model_version document a crash kept from the
        #: journal); the node publishes them like any other.
        self.startup_docs = self._journal_unrecorded_version()

    # ---- start-up --------------------------------------------------------------------------
    def _versions_dir(self):
        if self.config.versions_dir:
            return os.path.expanduser(self.config.versions_dir)
        return os.path.join(os.path.dirname(self.journal.path), "models")

    def _model_stem(self):
        return os.path.splitext(os.path.basename(self.config.model_path))[0]

    def _load_model(self):
        if not self.config.model_path:
            return None, ""
        path = os.path.expanduser(self.config.model_path)
        if self.config.apply_updates:
            latest = versions.latest_version(self._versions_dir(), self._model_stem())
            if latest is not None:
                path = latest[1]  # continue from the newest version this bridge wrote
        return WorldModel.load(path), path

    def _restore_tracks(self):
        """Rebuilds the live tracks from the journal (detected and not yet cleared or resolved),
        who holds them, and the tombstones of the holders a resolution overruled."""
        applied = {
            e["track_id"] for h in (self.model.history if self.model else []) for e in h["applied"]
        }
        tombstones = {}  # (robot, track id) -> Detection
        for rec in self.journal.records:
            if rec.get("type") != DOC_INCONSISTENCY:
                continue
            tid = rec["track_id"]
            # Journals from before the fleet name one robot, in "source".
            sources = list(rec.get("sources") or [rec["source"]["robot"]])
            if rec["event"] in ("cleared", "resolved"):
                self.tracker.tracks.pop(tid, None)
                for robot in rec.get("holders", []):
                    tombstones[(robot, tid)] = _detection_from_doc(rec)
                continue
            if rec["event"] == "seen" and tid in self.tracker.tracks:
                track = self.tracker.tracks[tid]
                track.sources, track.holders = sources, track.holders | {rec["source"]["robot"]}
                track.last_seen = rec["last_seen"]
                continue
            self.tracker.tracks[tid] = Track(
                track_id=tid,
                detection=_detection_from_doc(rec),
                first_seen=rec["first_seen"],
                last_seen=rec["last_seen"],
                attribution=rec["attribution"],
                applied=tid in applied,
                sources=sources,
                holders=set(sources),
            )
        for tid, track in sorted(self.tracker.tracks.items()):
            for robot in sorted(track.holders):
                self.fleet.view(robot).seed(track.detection, track.last_seen, tid)
        for (robot, _), det in sorted(tombstones.items()):
            self.fleet.view(robot).seed(det, 0.0, None)

    def _journal_unrecorded_version(self):
        """A crash between writing a version file and journaling it leaves the file without its
        model_version document; write that document now so the journal stays complete."""
        if self.model is None or not self.model.history:
            return []
        recorded = {
            r["version"] for r in self.journal.records if r.get("type") == DOC_MODEL_VERSION
        }
        last = self.model.history[-1]
        if last["version"] in recorded:
            return []
        return self.journal.append([self._version_doc(last, self.model_path)])

    def _version_doc(self, entry, path):
        return {
            "type": DOC_MODEL_VERSION,
            "version": entry["version"],
            "path": path,
            "stamp": entry["stamp"],
            "applied": entry["applied"],
            "text": "World Model version %d: %s"
            % (
                entry["version"],
                ", ".join("%s %s" % (a["action"], a["object_id"]) for a in entry["applied"]),
            ),
            "written_at": _now_iso(),
        }

    # ---- per cycle ---------------------------------------------------------------------------
    def process(self, cycle):
        """Handles one detection cycle. Returns (documents written, warnings).

        Documents are dicts already on disk (journal fsynced) in seq order; publish them as they
        are. Raises OSError when the journal cannot be written (state is then unchanged).
        """
        warnings, dets = [], []
        for det in cycle.detections:
            problems = det.problems()
            if problems:
                warnings.append("dropped an inconsistency: %s" % "; ".join(problems))
            else:
                dets.append(det)
        if self.config.merge_exceeding_gap_m > 0:
            dets = merge_touching(dets, self.config.merge_exceeding_gap_m)
        # A missing cluster over boxes taken away together names each of them (then the pieces
        # of one object seen past a post are merged back); an exceeding cluster over several
        # free regions stays one record.
        dets = [part for det in dets for part in self.attributor.split_over_objects(det, cycle.frame_id)]
        dets = self._one_missing_per_object(dets, cycle.frame_id)
        robot = self._robot(cycle)
        # Candidates advance even if the journal write below fails: that cycle was seen.
        dets = self.fleet.view(robot).confirmer.filter(cycle.stamp_s, dets)
        plan = self.fleet.plan(robot, dets, lambda d: self._missing_object(d, cycle.frame_id))
        unmatched = plan.new
        base = self.journal.next_seq
        new_ids = {i: base + n for n, i in enumerate(unmatched)}
        atts = {i: self.attributor.attribute(dets[i], cycle.frame_id) for i in unmatched}
        self._pair_moves(dets, unmatched, new_ids, atts)
        docs = [
            self._document(cycle, dets[i], new_ids[i], atts[i], [robot]) for i in unmatched
        ]
        docs += [
            self._seen(cycle, dets[i], self.tracker.tracks[tid], robot)
            for i, tid in sorted(plan.joins.items())
        ]
        docs += [
            self._ended(cycle, self.tracker.tracks[tid], plan.ends[tid], robot)
            for tid in sorted(plan.ends)
        ]
        self.journal.append(docs)
        new_tracks = [
            Track(new_ids[i], dets[i], cycle.stamp_s, cycle.stamp_s, atts[i]) for i in unmatched
        ]
        self.fleet.commit(plan, cycle.stamp_s, dets, new_tracks)
        if self.config.apply_updates:
            docs += self._apply_confirmed(cycle)
        return docs, warnings

    def _one_missing_per_object(self, dets, frame_id):
        """Merges the missing detections attributed to one modelled object in a cycle.

        Why: a removed box seen past a rack post arrives in pieces (the post hides a strip of its
        face, and the detector's tolerance keeps the cells next to the post), but the World Model
        gets one "object X missing", with the pieces' summed volume and joint bounds.
        """

        return merge_groups(dets, lambda d: self._missing_object(d, frame_id))

    def _missing_object(self, det, frame_id):
        """The modelled object a missing detection is attributed to, or None."""
        if det.kind != MISSING:
            return None
        att = self.attributor.attribute(det, frame_id)
        return att["object_id"] if att.get("type") == "object_missing" else None

    def _pair_moves(self, dets, unmatched, new_ids, atts):
        """Turns missing/exceeding pairs (new ones, or a new one with a live track) into moves."""
        live = [
            t for t in self.tracker.tracks.values() if t.attribution.get("type") != "object_moved"
        ]
        missing = [(new_ids[i], dets[i], atts[i]) for i in unmatched if dets[i].kind == MISSING]
        exceeding = [(new_ids[i], dets[i], atts[i]) for i in unmatched if dets[i].kind == EXCEEDING]
        new_keys = set(new_ids.values())
        missing += [
            (t.track_id, t.detection, t.attribution) for t in live if t.detection.kind == MISSING
        ]
        exceeding += [
            (t.track_id, t.detection, t.attribution) for t in live if t.detection.kind == EXCEEDING
        ]
        index_of = {new_ids[i]: i for i in unmatched}
        for mk, ek, disp in self.attributor.pair_moved(missing, exceeding):
            if mk not in new_keys and ek not in new_keys:
                continue  # both already reported; their documents cannot change
            m_att = atts[index_of[mk]] if mk in new_keys else self.tracker.tracks[mk].attribution
            if mk in new_keys:
                atts[index_of[mk]] = moved_attribution(m_att, disp, "missing", ek)
            if ek in new_keys:
                atts[index_of[ek]] = moved_attribution(m_att, disp, "exceeding", mk)

    def _robot(self, cycle):
        return cycle.robot_id or self.config.robot_id

    def _document(self, cycle, det, track_id, attribution, sources):
        return {
            "type": DOC_INCONSISTENCY,
            "event": "detected",
            "track_id": track_id,
            "kind": det.kind,
            "text": attribution["text"],
            "center": _vec(det.center),
            "volume_m3": det.volume_m3,
            "bounds": {"min": _vec(det.min), "max": _vec(det.max)},
            "cell_count": det.cell_count,
            "region": (
                {"id": det.region_id, "name": det.region_name}
                if det.region_id or det.region_name
                else None
            ),
            "frame_id": cycle.frame_id,
            "stamp": cycle.stamp_s,
            "first_seen": cycle.stamp_s,
            "last_seen": cycle.stamp_s,
            "cycles_seen": 1,
            "attribution": attribution,
            "source": self._source(cycle),
            "sources": list(sources),
            "thresholds": {
                "exceeding_ratio": cycle.exceeding_ratio,
                "missing_ratio": cycle.missing_ratio,
                "volume_threshold_m3": cycle.volume_threshold_m3,
            },
            "world_model": self._model_ref(),
            "written_at": _now_iso(),
        }

    def _seen(self, cycle, det, track, robot):
        """Another robot confirms a live change: no new update, the sources grow."""
        doc = self._document(
            cycle, det, track.track_id, track.attribution, track.sources + [robot]
        )
        doc.update(
            {
                "event": "seen",
                "text": "seen by %s too: %s" % (robot, track.attribution.get("text", "")),
                "first_seen": track.first_seen,
                "last_seen": cycle.stamp_s,
                "cycles_seen": track.cycles_seen + 1,
            }
        )
        return doc

    def _ended(self, cycle, track, event, robot):
        """``cleared``: its last holder no longer sees it; ``resolved``: one holder no longer
        sees it while others still report it from older looks (fleet.py)."""
        doc = self._document(
            cycle, track.detection, track.track_id, track.attribution, track.sources
        )
        text = track.attribution.get("text", "")
        doc.update(
            {
                "event": event,
                "text": (
                    "gone: " + text if event == "cleared" else "resolved by %s: %s" % (robot, text)
                ),
                "first_seen": track.first_seen,
                "last_seen": track.last_seen,
                "cycles_seen": track.cycles_seen,
            }
        )
        if event == "resolved":
            doc["resolved_by"] = robot
            doc["holders"] = sorted(track.holders - {robot})
        return doc

    def _source(self, cycle):
        return {
            "robot": self._robot(cycle),
            "node": cycle.source_node,
            "mode": cycle.mode,
            "model_id": cycle.model_id,
            "target_id": cycle.target_id,
            "algorithm": cycle.algorithm,
        }

    def _model_ref(self):
        if self.model is None:
            return None
        return {"path": self.model_path, "version": self.model.version}

    # ---- model updates -----------------------------------------------------------------------
    def _apply_confirmed(self, cycle):
        confirmed = [
            t
            for t in sorted(self.tracker.tracks.values(), key=lambda t: t.track_id)
            if not t.applied and t.cycles_seen >= self.config.confirm_cycles
        ]
        if not confirmed:
            return []
        work = self.model.copy()
        entries = []
        for t in confirmed:
            entry = versions.apply_update(work, t.track_id, t.attribution, t.detection)
            if entry is not None:
                entries.append(entry)
        if entries:
            work.version = self.model.version + 1
            work.history.append(
                {"version": work.version, "stamp": cycle.stamp_s, "applied": entries}
            )
            path = versions.write_version(work, self._versions_dir(), self._model_stem())
        for t in confirmed:
            t.applied = True
        if not entries:
            return []
        self.model, self.model_path = work, path
        self.attributor = Attributor(self.model, self.config)
        return self.journal.append([self._version_doc(work.history[-1], path)])

    def close(self):
        self.journal.close()


def _detection_from_doc(rec):
    region = rec.get("region") or {}
    return Detection(
        kind=rec["kind"],
        center=tuple(rec["center"]),
        volume_m3=rec["volume_m3"],
        min=tuple(rec["bounds"]["min"]),
        max=tuple(rec["bounds"]["max"]),
        cell_count=rec.get("cell_count", 0),
        region_id=region.get("id", ""),
        region_name=region.get("name", ""),
    )


def _vec(v):
    return [float(x) for x in v]


def _now_iso():
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="milliseconds")
