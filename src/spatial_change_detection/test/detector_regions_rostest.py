#!/usr/bin/env python3
"""detector_node in regions mode: regions from params, changed while it runs."""
import os
import sys
import unittest

import rospy
import rostest
from octomap_compat_msgs.msg import Octomap
from scd_msgs.msg import Inconsistency, InconsistencyArray
from std_srvs.srv import Trigger

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from detector_test_common import LastMessage, octomap_msg  # noqa: E402

RES = 0.05
INTRUDER = ((0.45, 0.45, 0.45), (0.55, 0.55, 0.55))  # inside the free "shelf" region


def summary(msg):
    return sorted((item.kind, item.region_id) for item in msg.inconsistencies)


class DetectorRegionsMode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("detector_regions_rostest")
        cls.out = LastMessage("/detector/inconsistencies", InconsistencyArray)
        cls.target_pub = rospy.Publisher("/target_octomap", Octomap, queue_size=1, latch=True)
        cls.target_pub.publish(octomap_msg([INTRUDER], RES))

    def test_1_intruded_free_region_and_emptied_occupied_region(self):
        expected = [(Inconsistency.EXCEEDING, "shelf"), (Inconsistency.MISSING, "box_1")]
        msg = self.out.wait_for(lambda m: summary(m) == expected)
        self.assertIsNotNone(msg, "expected shelf exceeding and box_1 missing, got %s" %
                             (summary(self.out.msg) if self.out.msg else None))
        exceeding = [i for i in msg.inconsistencies if i.kind == Inconsistency.EXCEEDING][0]
        self.assertAlmostEqual(exceeding.center.x, 0.5, delta=RES)
        self.assertAlmostEqual(exceeding.volume, 0.001, delta=0.0001)
        self.assertEqual(exceeding.region_name, "free shelf")
        self.assertEqual(msg.mode, InconsistencyArray.MODE_REGIONS)

    def test_2_a_region_changed_at_runtime_changes_the_result(self):
        self.assertIsNotNone(self.out.wait_for(lambda m: len(m.inconsistencies) == 2))
        count = self.out.count
        rospy.set_param("/regions/regions/box_1/state", "free")  # nothing there: now consistent
        msg = self.out.wait_for(lambda m: summary(m) == [(Inconsistency.EXCEEDING, "shelf")], after_count=count)
        self.assertIsNotNone(msg, "the periodic param check did not pick up the changed region")
        count = self.out.count
        rospy.set_param("/regions/regions/box_2",
                        {"name": "box two", "center": [1.3, 0.5, 0.2], "size": [0.2, 0.2, 0.2], "state": "occupied"})
        rospy.wait_for_service("/detector/reload_regions", timeout=10)
        self.assertTrue(rospy.ServiceProxy("/detector/reload_regions", Trigger)().success)
        msg = self.out.wait_for(lambda m: (Inconsistency.MISSING, "box_2") in summary(m), after_count=count)
        self.assertIsNotNone(msg, "a region added at runtime was not checked")

    def test_3_bad_region_is_refused_and_the_rest_still_checked(self):
        rospy.set_param("/regions/regions/flat", {"center": [0, 0, 0], "size": [0.0, 1, 1], "state": "free"})
        response = rospy.ServiceProxy("/detector/reload_regions", Trigger)()
        self.assertFalse(response.success)
        self.assertIn("1 refused", response.message)
        count = self.out.count
        self.target_pub.publish(octomap_msg([INTRUDER], RES, stamp_s=5.0))
        msg = self.out.wait_for(lambda m: m.header.stamp.to_sec() == 5.0, after_count=count)
        self.assertIsNotNone(msg, "detector_node stopped answering after a bad region")
        self.assertIn((Inconsistency.EXCEEDING, "shelf"), summary(msg))


if __name__ == "__main__":
    rostest.rosrun("spatial_change_detection", "detector_regions_rostest", DetectorRegionsMode)
