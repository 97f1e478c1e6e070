#!/usr/bin/env python3
"""detector_node with ~camera_frame: a removed box is reported only once a camera pose looked at it."""
import os
import sys
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from octomap_compat_msgs.msg import Octomap
from scd_msgs.msg import Inconsistency, InconsistencyArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from detector_test_common import LastMessage, kinds, octomap_msg  # noqa: E402

RES = 0.05
BOX_A = ((0.2, 0.2, 0.0), (0.4, 0.4, 0.2))  # in the model only: missing
BOX_B = ((1.0, 0.5, 0.0), (1.2, 0.7, 0.3))  # in the target only: exceeding (not subject to the test)
CAMERA = "test_camera_optical_frame"


def camera_tf(position, look_at):
    """world -> optical frame (z forward, x right, y down) at `position` looking at `look_at`."""
    z = np.subtract(look_at, position, dtype=float)
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    r = np.column_stack([x, y, z])
    w = np.sqrt(max(1e-12, 1.0 + np.trace(r))) / 2.0
    q = [(r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w), (r[1, 0] - r[0, 1]) / (4 * w), w]
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id = "world"
    t.child_frame_id = CAMERA
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = position
    t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w = q
    return t


class DetectorHeadOn(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("detector_head_on_rostest")
        cls.out = LastMessage("/detector/inconsistencies", InconsistencyArray)
        cls.tf = tf2_ros.StaticTransformBroadcaster()
        cls.model_pub = rospy.Publisher("/model_octomap", Octomap, queue_size=1, latch=True)
        cls.target_pub = rospy.Publisher("/target_octomap", Octomap, queue_size=1, latch=True)

    def publish_target(self, stamp_s):
        count = self.out.count
        self.target_pub.publish(octomap_msg([BOX_B], RES, stamp_s=stamp_s))
        return count

    def test_removed_box_waits_for_a_camera_that_looked_at_it(self):
        # The camera stands at the room's far end looking away from the removed box.
        self.tf.sendTransform(camera_tf((1.5, 0.5, 0.5), (3.0, 0.5, 0.5)))
        time.sleep(1.0)  # the node samples tf at 20 Hz
        self.model_pub.publish(octomap_msg([BOX_A], RES))
        count = self.publish_target(1.0)
        msg = self.out.wait_for(lambda m: len(m.inconsistencies) > 0, after_count=count)
        self.assertIsNotNone(msg, "no cycle output")
        self.assertEqual(kinds(msg), [Inconsistency.EXCEEDING], "a box no camera looked at was reported missing")

        # Now a camera pose in front of the box, looking at it; the next map is compared again.
        self.tf.sendTransform(camera_tf((0.3, -0.6, 0.6), (0.3, 0.3, 0.1)))
        time.sleep(1.0)
        count = self.publish_target(2.0)
        msg = self.out.wait_for(lambda m: Inconsistency.MISSING in kinds(m), after_count=count)
        self.assertIsNotNone(msg, "the box the camera looked at was not reported missing")
        self.assertEqual(kinds(msg), [Inconsistency.EXCEEDING, Inconsistency.MISSING])


if __name__ == "__main__":
    rostest.rosrun("spatial_change_detection", "detector_head_on", DetectorHeadOn)
