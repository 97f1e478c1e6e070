#!/usr/bin/env python3
"""detector_node in octree mode: real octrees in, inconsistencies out, reconfigure, bad input."""
import os
import sys
import unittest

import rospy
import rostest
from dynamic_reconfigure.client import Client
from octomap_compat_msgs.msg import Octomap
from scd_msgs.msg import Inconsistency, InconsistencyArray
from std_msgs.msg import Float64

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from detector_test_common import LastMessage, kinds, octomap_msg  # noqa: E402

RES = 0.05
BOX_A = ((0.2, 0.2, 0.0), (0.4, 0.4, 0.2))  # in the model only: missing, 0.008 m^3
BOX_B = ((1.0, 0.5, 0.0), (1.2, 0.7, 0.3))  # in the target only: exceeding, 0.012 m^3


def find(msg, kind):
    return [item for item in msg.inconsistencies if item.kind == kind]


class DetectorOctreeMode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("detector_octree_rostest")
        cls.out = LastMessage("/detector/inconsistencies", InconsistencyArray)
        cls.cycle = LastMessage("/detector/cycle_time_s", Float64)
        cls.model_pub = rospy.Publisher("/model_octomap", Octomap, queue_size=1, latch=True)
        cls.target_pub = rospy.Publisher("/target_octomap", Octomap, queue_size=1, latch=True)
        cls.model_pub.publish(octomap_msg([BOX_A], RES))
        cls.target_pub.publish(octomap_msg([BOX_B], RES, stamp_s=1.0))

    def expect_box(self, item, box, volume):
        for axis, name in enumerate("xyz"):
            centre = 0.5 * (box[0][axis] + box[1][axis])
            self.assertAlmostEqual(getattr(item.center, name), centre, delta=RES)
        self.assertAlmostEqual(item.volume, volume, delta=0.1 * volume)

    def test_1_finds_the_added_and_the_removed_box(self):
        msg = self.out.wait_for(lambda m: len(m.inconsistencies) == 2)
        self.assertIsNotNone(msg, "no InconsistencyArray with two clusters")
        self.assertEqual(kinds(msg), [Inconsistency.EXCEEDING, Inconsistency.MISSING])
        self.expect_box(find(msg, Inconsistency.EXCEEDING)[0], BOX_B, 0.012)
        self.expect_box(find(msg, Inconsistency.MISSING)[0], BOX_A, 0.008)
        self.assertEqual(msg.header.frame_id, "world")
        self.assertEqual(msg.mode, InconsistencyArray.MODE_OCTREE)
        self.assertEqual(msg.algorithm, "fast")
        self.assertIsNotNone(self.cycle.wait_for(lambda m: m.data > 0.0), "no cycle time published")

    def test_2_dynamic_reconfigure_changes_the_output(self):
        self.assertIsNotNone(self.out.wait_for(lambda m: len(m.inconsistencies) == 2))
        client = Client("/detector", timeout=10)
        count = self.out.count
        client.update_configuration({"volume_threshold_m3": 0.01, "algorithm": "thesis"})
        msg = self.out.wait_for(lambda m: len(m.inconsistencies) == 1, after_count=count)
        self.assertIsNotNone(msg, "raising volume_threshold_m3 did not drop the 0.008 m^3 cluster")
        self.assertEqual(kinds(msg), [Inconsistency.EXCEEDING])
        self.assertEqual(msg.algorithm, "thesis")
        self.assertAlmostEqual(msg.volume_threshold, 0.01)
        count = self.out.count
        client.update_configuration({"volume_threshold_m3": 0.001, "algorithm": "fast"})
        self.assertIsNotNone(self.out.wait_for(lambda m: len(m.inconsistencies) == 2, after_count=count))

    def test_3_bad_input_is_refused_and_the_node_keeps_running(self):
        malformed = octomap_msg([BOX_B], RES)
        malformed.data = [-1] * 500
        unknown_id = octomap_msg([BOX_B], RES, binary=False)
        unknown_id.id = "NoSuchOcTree"
        empty = octomap_msg([BOX_B], RES)
        empty.data = []
        bad = [malformed, unknown_id, empty, octomap_msg([BOX_B], 0.1), octomap_msg([BOX_B], RES, frame="map")]
        for msg in bad:
            self.target_pub.publish(msg)
            rospy.sleep(0.3)
        # Box B moved by 0.4 m in x: the output must follow a good target after all that.
        moved = ((0.6, 0.5, 0.0), (0.8, 0.7, 0.3))
        count = self.out.count
        self.target_pub.publish(octomap_msg([moved], RES, binary=False, stamp_s=2.0))
        msg = self.out.wait_for(lambda m: m.header.stamp.to_sec() == 2.0, after_count=count)
        self.assertIsNotNone(msg, "detector_node stopped answering after bad input")
        self.expect_box(find(msg, Inconsistency.EXCEEDING)[0], moved, 0.012)


if __name__ == "__main__":
    rostest.rosrun("spatial_change_detection", "detector_octree_rostest", DetectorOctreeMode)
