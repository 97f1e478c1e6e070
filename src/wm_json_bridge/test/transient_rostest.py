#!/usr/bin/env python3
"""rostest: the bridge node's default confirmation drops a transient, reports a placed box.

Each cycle carries a "person" cluster that never changes for PERSON_CYCLES cycles and then is gone
(a glimpse at the edge of the view, carved free later), and a "box" cluster whose volume grows
over its first cycles (each frame sees more of it) and then stays. Cycles are published one at a
time, each once the previous one's documents are in; with the defaults (report_min_cycles 3,
report_ungrown_min_cycles 10, report_growing_min_cycles 2) the journal must hold exactly one
"detected": the box, at its second cycle (it grew at it).
"""

import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import roslib.packages
import rospy
import rostest
from geometry_msgs.msg import Point
from scd_msgs.msg import Inconsistency, InconsistencyArray
from std_msgs.msg import String

from wm_json_bridge.journal import read_journal

PERSON_CYCLES = 6
N_CYCLES = 9
BOX_VOLUMES_M3 = [0.001, 0.0015, 0.002]  # then 0.002 on
WAIT_S = 15.0


def cluster(center, half, volume_m3):
    return Inconsistency(
        kind=Inconsistency.EXCEEDING,
        center=Point(*center),
        volume=volume_m3,
        min=Point(*(c - h for c, h in zip(center, half))),
        max=Point(*(c + h for c, h in zip(center, half))),
        cell_count=int(round(volume_m3 / 8e-6)),
    )


def cycle_msg(k):
    msg = InconsistencyArray(mode=InconsistencyArray.MODE_OCTREE, model_id="model.ot",
                             target_id="/octomap_full", algorithm="fast", volume_threshold=0.0008)
    msg.header.stamp = rospy.Time.from_sec(1000.0 + 0.1 * k)
    msg.header.frame_id = "world"
    box_volume = BOX_VOLUMES_M3[min(k, len(BOX_VOLUMES_M3) - 1)]
    msg.inconsistencies = [cluster((3.0, 0.0, 0.45), (0.1, 0.1, 0.1), box_volume)]
    if k < PERSON_CYCLES:
        msg.inconsistencies.append(cluster((1.0, -1.2, 1.0), (0.02, 0.15, 0.3), 0.002))
    return msg


class TransientTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="wm_bridge_transient_")
        self.journal = os.path.join(self.tmp, "updates.jsonl")
        self.received = []
        self.sub = rospy.Subscriber(
            "/test/updates", String, lambda m: self.received.append(json.loads(m.data)),
            queue_size=100)
        self.pub = rospy.Publisher("/test/inconsistencies", InconsistencyArray, queue_size=10)
        exe = roslib.packages.find_node("wm_json_bridge", "wm_json_bridge_node")[0]
        # No confirmation parameter given: the node's defaults are under test.
        self.proc = subprocess.Popen(
            [exe, "__name:=bridge_under_test", "_journal_path:=" + self.journal,
             "inconsistencies:=/test/inconsistencies", "world_model_updates:=/test/updates"])
        self.wait_for(
            lambda: self.pub.get_num_connections() > 0 and self.sub.get_num_connections() > 0,
            "the node connects")

    def tearDown(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            self.proc.wait(10)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def wait_for(self, cond, what):
        deadline = time.time() + WAIT_S
        while not cond():
            self.assertLess(time.time(), deadline, "timed out waiting until " + what)
            rospy.sleep(0.05)

    def test_person_glimpse_gives_nothing_growing_box_one_update_at_its_second_cycle(self):
        detected_after = {}
        for k in range(N_CYCLES):
            # Paced by time: a cycle that confirms nothing writes no document to wait on.
            self.pub.publish(cycle_msg(k))
            rospy.sleep(0.4)
            for d in self.received:
                if d.get("event") == "detected":
                    detected_after.setdefault(d["seq"], (k, d))
        self.assertIsNone(self.proc.poll(), "the node died")
        detected = [r for r in read_journal(self.journal).records if r["event"] == "detected"]
        self.assertEqual(len(detected), 1, [r["text"] for r in detected])
        self.assertAlmostEqual(detected[0]["center"][0], 3.0)
        self.assertEqual([k for k, _ in detected_after.values()], [1])


if __name__ == "__main__":
    rospy.init_node("transient_tester")
    rostest.rosrun("wm_json_bridge", "transient", TransientTest)
