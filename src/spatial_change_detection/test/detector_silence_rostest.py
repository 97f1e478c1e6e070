#!/usr/bin/env python3
"""A detector that gets no map warns within a few seconds, naming each topic it waits on."""
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Log

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from detector_test_common import octomap_msg  # noqa: E402
from octomap_compat_msgs.msg import Octomap  # noqa: E402

TARGET, MODEL = "/octree_builder/octomap", "/no_model_here"


class Warnings:
    def __init__(self):
        self.lock = threading.Lock()
        self.texts = []
        self.sub = rospy.Subscriber("/rosout", Log, self._callback, queue_size=100)

    def _callback(self, msg):
        if msg.name == "/detector" and msg.level == Log.WARN:
            with self.lock:
                self.texts.append((time.time(), msg.msg))

    def wait_naming(self, topic, since, timeout_s):
        deadline = time.time() + timeout_s
        while time.time() < deadline:
            with self.lock:
                hits = [t for stamp, t in self.texts if stamp >= since and topic in t]
            if hits:
                return hits[0]
            time.sleep(0.05)
        return None


class DetectorSilenceTest(unittest.TestCase):
    def test_silence_names_both_topics_then_stops_for_the_one_that_speaks(self):
        warnings = Warnings()
        start = time.time()
        # input_timeout_s is 1 s in the .test; "a few seconds" leaves room for a loaded machine.
        for topic in (TARGET, MODEL):
            text = warnings.wait_naming(topic, start, 10.0)
            self.assertIsNotNone(text, "no warning naming %s" % topic)
            self.assertIn("no map", text)
        pub = rospy.Publisher(MODEL, Octomap, queue_size=1, latch=True)
        pub.publish(octomap_msg([((0.4, 0.4, 0.0), (0.6, 0.6, 0.2))]))
        time.sleep(2.5)  # the model arrives; warnings sent after this must name the target only
        since = time.time()
        self.assertIsNotNone(warnings.wait_naming(TARGET, since, 10.0), "target warning stopped")
        self.assertIsNone(warnings.wait_naming(MODEL, since, 0.1), "the model did arrive")


if __name__ == "__main__":
    rospy.init_node("detector_silence_test")
    rostest.rosrun("spatial_change_detection", "detector_silence", DetectorSilenceTest)
