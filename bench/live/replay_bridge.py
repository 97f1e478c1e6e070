#!/usr/bin/env python3
"""Re-runs the World Model bridge on a live pass's recorded detector cycles with other settings.

Usage: replay_bridge.py --bag inconsistencies_walker.bag --model wm.json --out record.json
       [--config wm_bridge.yaml] [--set KEY=YAML_VALUE ...]
Why: a live pass takes minutes of real time, while the bridge only sees the detector's cycles,
which do not depend on it; replaying them compares confirmation rules in a second. Writes the same
JSON as bench/live/record_live.py (each update with the bag time it arrived), for report.py.
"""
import argparse
import json
import os
import sys
import tempfile

import rosbag
import yaml
from wm_json_bridge.bridge import Bridge
from wm_json_bridge.config import BridgeConfig
from wm_json_bridge.ros_node import cycle_from_msg


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bag", required=True, help="/detector/inconsistencies bag (run_live.sh)")
    p.add_argument("--model", required=True, help="World Model JSON")
    p.add_argument("--config", default="", help="bridge YAML (default: BridgeConfig defaults)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override one parameter")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    params = {}
    if a.config:
        with open(a.config) as f:
            params.update(yaml.safe_load(f) or {})
    for item in a.set:
        key, _, value = item.partition("=")
        params[key] = yaml.safe_load(value)
    with tempfile.TemporaryDirectory() as tmp:
        params.update(model_path=a.model, journal_path=os.path.join(tmp, "journal.jsonl"))
        bridge = Bridge(BridgeConfig.from_dict(params))
        updates = []
        with rosbag.Bag(a.bag) as bag:
            for _, msg, t in bag.read_messages(topics=["/detector/inconsistencies"]):
                docs, _ = bridge.process(cycle_from_msg(msg, "/detector"))
                updates += [{"received_s": t.to_sec(), "doc": d} for d in docs]
        bridge.close()
    with open(a.out, "w") as f:
        json.dump({"updates": updates, "cycles": [], "clock_end_s": 0.0}, f)
    print("replayed: %d documents" % len(updates))
    return 0


if __name__ == "__main__":
    sys.exit(main())
