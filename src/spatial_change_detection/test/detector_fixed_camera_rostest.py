#!/usr/bin/env python3
"""detector_node with the fixed-camera profile on maps of one view each, as a static camera gives
them: every free leaf holds one miss (p 0.40) and every occupied one one hit (p 0.70). The
robot profile's firm-free test would call all of that free space grazed and drop the new box."""
import math
import os
import sys
import unittest

import rospy
import rostest
from octomap_compat_msgs.msg import Octomap
from scd_msgs.msg import Inconsistency, InconsistencyArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from detector_test_common import LastMessage, octomap_msg  # noqa: E402

RES = 0.05
ONE_VIEW = (math.log(0.7 / 0.3), math.log(0.4 / 0.6))  # liboctomap's hit and miss log-odds
BOX_OLD = ((0.2, 0.2, 0.0), (0.4, 0.4, 0.2))  # in the model only
BOX_NEW = ((1.0, 0.5, 0.0), (1.2, 0.7, 0.3))  # in the target only


class DetectorFixedCameraOneView(unittest.TestCase):
    def test_finds_the_added_and_the_removed_box_in_one_view_maps(self):
        rospy.init_node("detector_fixed_camera_rostest")
        out = LastMessage("/detector/inconsistencies", InconsistencyArray)
        model = rospy.Publisher("/model_octomap", Octomap, queue_size=1, latch=True)
        target = rospy.Publisher("/target_octomap", Octomap, queue_size=1, latch=True)
        model.publish(octomap_msg([BOX_OLD], RES, binary=False, log_odds=ONE_VIEW))
        target.publish(octomap_msg([BOX_NEW], RES, binary=False, stamp_s=2.0, log_odds=ONE_VIEW))
        msg = out.wait_for(lambda m: len(m.inconsistencies) == 2)
        self.assertIsNotNone(msg, "not both boxes reported from one-view maps: last %s" % out.msg)
        exceeding = [i for i in msg.inconsistencies if i.kind == Inconsistency.EXCEEDING]
        self.assertEqual(len(exceeding), 1)
        self.assertAlmostEqual(exceeding[0].center.x, 1.1, delta=RES)
        self.assertAlmostEqual(exceeding[0].center.y, 0.6, delta=RES)


if __name__ == "__main__":
    rostest.rosrun("spatial_change_detection", "detector_fixed_camera", DetectorFixedCameraOneView)
