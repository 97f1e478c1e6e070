#!/usr/bin/env python3
"""rostest: the bridge survives SIGKILL mid-stream without losing or duplicating documents.

Stream: cycle k reports inconsistencies D(k-1) and D(k) (each lasts two cycles), so every D(j) must
give exactly one "detected" and one "cleared" document. Each cycle is re-published until its
documents are in the journal (a detector repeats itself too; dedup must swallow the repeats).
At cycle KILL the node is SIGKILLed right after the cycle is published, a torn half line is
appended to the journal (a crash mid-write), the node is restarted and the stream goes on.
Cycle 3 also carries a NaN inconsistency that must be dropped while the node keeps running.
"""

import json
import math
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import roslib.packages
import rospkg
import rospy
import rostest
from geometry_msgs.msg import Point
from scd_msgs.msg import Inconsistency, InconsistencyArray
from std_msgs.msg import String

from wm_json_bridge.journal import read_journal

N_CYCLES = 10
KILL = 6
TORN = b'{"seq":999,"type":"inconsistency","event":"detec'
WAIT_S = 20.0


def inconsistency(j, nan=False):
    x = 0.5 * j
    c = Point(float("nan") if nan else x, -2.0, 0.5)
    return Inconsistency(
        kind=Inconsistency.EXCEEDING if j % 2 else Inconsistency.MISSING,
        center=c,
        volume=0.002,
        min=Point(x - 0.05, -2.05, 0.45),
        max=Point(x + 0.05, -1.95, 0.55),
        cell_count=16,
        region_id="bad" if nan else "d%d" % j,
        region_name="test %d" % j,
    )


def cycle_msg(k):
    msg = InconsistencyArray(
        mode=InconsistencyArray.MODE_REGIONS,
        model_id="/regions",
        target_id="test",
        exceeding_ratio=0.0,
        missing_ratio=0.0,
        volume_threshold=0.001,
        algorithm="fast",
    )
    msg.header.stamp = rospy.Time.from_sec(1000.0 + k)
    msg.header.frame_id = "world"
    msg.inconsistencies = [inconsistency(j) for j in (k - 1, k) if j >= 1]
    if k == 3:
        msg.inconsistencies.append(inconsistency(99, nan=True))
    return msg


def key(doc):
    return (doc["region"]["id"], doc["event"])


class CrashRestartTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="wm_bridge_rostest_")
        self.journal = os.path.join(self.tmp, "updates.jsonl")
        self.received = []
        self.sub = rospy.Subscriber("/test/updates", String, self.on_doc, queue_size=1000)
        self.pub = rospy.Publisher("/test/inconsistencies", InconsistencyArray, queue_size=10)
        self.proc = None

    def tearDown(self):
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            self.proc.wait(10)
        shutil.rmtree(self.tmp, ignore_errors=True)

    def on_doc(self, msg):
        self.received.append(json.loads(msg.data))

    def start_node(self):
        exe = roslib.packages.find_node("wm_json_bridge", "wm_json_bridge_node")[0]
        model = os.path.join(
            os.path.dirname(rospkg.RosPack().get_path("wm_json_bridge")),
            "..",
            "config",
            "world_model_example.json",
        )
        self.proc = subprocess.Popen(
            [
                exe,
                "__name:=bridge_under_test",
                "_journal_path:=" + self.journal,
                "_model_path:=" + os.path.abspath(model),
                "_report_min_cycles:=1",  # each D(j) lasts two cycles, and repeats re-send a cycle
                "inconsistencies:=/test/inconsistencies",
                "world_model_updates:=/test/updates",
            ]
        )
        self.wait_for(
            lambda: self.pub.get_num_connections() > 0 and self.sub.get_num_connections() > 0,
            "node connects",
        )

    def wait_for(self, cond, what):
        deadline = time.time() + WAIT_S
        while not cond():
            self.assertLess(time.time(), deadline, "timed out waiting until " + what)
            rospy.sleep(0.05)

    def journal_keys(self):
        return [key(r) for r in read_journal(self.journal).records]

    def expected_after(self, k):
        keys = {("d%d" % k, "detected")}
        if k >= 3:
            keys.add(("d%d" % (k - 2), "cleared"))
        return keys

    def run_cycle(self, k):
        """Publishes cycle k every 0.3 s until its documents are in the journal."""
        deadline = time.time() + WAIT_S
        while not self.expected_after(k) <= set(self.journal_keys()):
            self.assertLess(time.time(), deadline, "cycle %d never journaled" % k)
            self.pub.publish(cycle_msg(k))
            rospy.sleep(0.3)

    def crash(self, k):
        self.pub.publish(cycle_msg(k))
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait(10)
        self.wait_for(lambda: self.sub.get_num_connections() == 0, "the dead publisher drops")
        with open(self.journal, "ab") as f:
            f.write(TORN)
        return {r["seq"] for r in read_journal(self.journal).records}

    def test_no_document_lost_or_duplicated(self):
        self.start_node()
        for k in range(1, KILL):
            self.run_cycle(k)
        received_before_kill = len(self.received)
        on_disk_at_kill = self.crash(KILL)
        self.start_node()
        for k in range(KILL, N_CYCLES + 1):
            self.run_cycle(k)
        rospy.sleep(0.5)  # let the last publications arrive

        records = read_journal(self.journal).records
        seqs = [r["seq"] for r in records]
        self.assertEqual(seqs, list(range(1, len(records) + 1)), "seq contiguous from 1")
        keys = [key(r) for r in records]
        self.assertEqual(len(keys), len(set(keys)), "no document written twice")
        expected = set()
        for k in range(1, N_CYCLES + 1):
            expected |= self.expected_after(k)
        self.assertEqual(set(keys), expected, "every inconsistency detected and cleared once")
        self.assertNotIn("bad", {r["region"]["id"] for r in records}, "NaN input dropped")
        with open(self.journal + ".torn", "rb") as f:
            self.assertIn(TORN, f.read(), "torn line moved aside")

        by_seq = {r["seq"]: r for r in records}
        got = [d["seq"] for d in self.received]
        self.assertEqual(len(got), len(set(got)), "no document published twice")
        for doc in self.received:
            self.assertEqual(doc, by_seq[doc["seq"]], "published == journaled")
        # Documents journaled but never published can only be those of the killed cycle, which
        # the node wrote but had no time to publish before SIGKILL.
        kill_keys = self.expected_after(KILL)
        for seq in set(by_seq) - set(got):
            self.assertIn(seq, on_disk_at_kill, "only pre-kill documents may be unpublished")
            self.assertIn(key(by_seq[seq]), kill_keys)
        self.assertGreater(received_before_kill, 0)
        self.assertTrue(all(math.isfinite(v) for r in records for v in r["center"]))


if __name__ == "__main__":
    rospy.init_node("bridge_crash_tester")
    rostest.rosrun("wm_json_bridge", "bridge_crash_restart", CrashRestartTest)
