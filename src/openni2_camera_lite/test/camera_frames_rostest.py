#!/usr/bin/env python3
"""The camera frames of camera_frames.launch, looked up with tf2 (launched by camera_frames.test):
optical frames look along camera_link's x, with x right and y down (REP 103), and the RGB and
depth cameras sit at openni2_launch's offsets."""
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from scipy.spatial.transform import Rotation


class CameraFramesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("camera_frames_rostest")
        cls.buffer = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.buffer)

    def lookup(self, child):
        t = self.buffer.lookup_transform("xtion_link", child, rospy.Time(0), rospy.Duration(20.0)).transform
        r = t.rotation
        return (np.array([t.translation.x, t.translation.y, t.translation.z]),
                Rotation.from_quat([r.x, r.y, r.z, r.w]))

    def check_optical(self, child, y_m):
        origin, rotation = self.lookup(child)
        np.testing.assert_allclose(origin, [0.0, y_m, 0.0], atol=1e-9)
        # Columns: the optical axes in camera_link.
        m = rotation.as_matrix()
        np.testing.assert_allclose(m[:, 2], [1, 0, 0], atol=1e-9)   # z: forward
        np.testing.assert_allclose(m[:, 0], [0, -1, 0], atol=1e-9)  # x: right
        np.testing.assert_allclose(m[:, 1], [0, 0, -1], atol=1e-9)  # y: down

    def test_rgb_optical_frame(self):
        self.check_optical("xtion_rgb_optical_frame", -0.045)

    def test_depth_optical_frame(self):
        self.check_optical("xtion_depth_optical_frame", -0.02)

    def test_frames_are_static(self):
        self.lookup("xtion_rgb_optical_frame")
        # Static transforms answer for any time, long after they were sent.
        self.buffer.lookup_transform("xtion_link", "xtion_depth_optical_frame", rospy.Time(1e9))

    def test_no_frame_under_the_default_prefix(self):
        self.lookup("xtion_rgb_optical_frame")
        self.assertFalse(self.buffer.can_transform("camera_link", "camera_rgb_optical_frame", rospy.Time(0)))


if __name__ == "__main__":
    rostest.rosrun("openni2_camera_lite", "camera_frames", CameraFramesTest)
