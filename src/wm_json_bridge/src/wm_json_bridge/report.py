"""The detector's offline report (``detect --json``, format "spatial_change_detection/detect/1")
as a bridge Cycle, so the bridge runs without ROS on the detector's CLI output."""

import json

from .detections import Cycle, Detection

REPORT_FORMAT = "spatial_change_detection/detect/1"


def cycle_from_report(doc, stamp_s=0.0, source_node="detect"):
    """Cycle of one report dict. Raises ValueError naming what is wrong with it."""
    if not isinstance(doc, dict) or doc.get("format") != REPORT_FORMAT:
        raise ValueError("not a %s report" % REPORT_FORMAT)
    try:
        dets = [
            Detection(
                kind=c["kind"],
                center=tuple(c["center"]),
                volume_m3=float(c["volume"]),
                min=tuple(c["min"]),
                max=tuple(c["max"]),
                cell_count=int(c.get("cells", 0)),
                region_id=c.get("region_id", ""),
                region_name=c.get("region_name", ""),
            )
            for c in doc["clusters"]
        ]
        return Cycle(
            stamp_s=float(stamp_s),
            frame_id=doc["frame_id"],
            detections=dets,
            mode=doc["mode"],
            model_id=doc.get("regions") or doc.get("model") or "",
            target_id=doc.get("target") or "",
            algorithm=doc.get("algorithm", ""),
            exceeding_ratio=float(doc.get("exceeding_ratio", 0.0)),
            missing_ratio=float(doc.get("missing_ratio", 0.0)),
            volume_threshold_m3=float(doc.get("volume_threshold", 0.0)),
            source_node=source_node,
        )
    except (KeyError, TypeError) as e:
        raise ValueError("report is missing or has a bad field: %s" % e) from None


def load_report(path, stamp_s=0.0):
    with open(path, "r", encoding="utf-8") as f:
        try:
            doc = json.load(f)
        except ValueError as e:
            raise ValueError("%s: not valid JSON: %s" % (path, e)) from None
    return cycle_from_report(doc, stamp_s, source_node="detect %s" % path)
