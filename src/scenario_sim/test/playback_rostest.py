#!/usr/bin/env python3
"""rostest: a small generated bag played through launch/playback.launch yields PointCloud2 on
/camera/depth_registered/points that matches the bag's depth images pixel for pixel.

Named *_rostest.py (not test_*.py) so that plain pytest does not collect it without a master.
"""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import numpy as np
import rosbag
import rospy
import rostest
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "src"))
from scenario_sim.cli import main as make_scenario  # noqa: E402

REPO_ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
PLAYBACK = os.path.join(REPO_ROOT, "launch", "playback.launch")
SCENE = os.path.join(REPO_ROOT, "config", "scenes", "one_rack.yaml")
FRAMES = 4
WAIT_S = 60.0


class PlaybackLaunchTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="playback_rostest_")
        self.bag = os.path.join(self.tmp, "tiny.bag")
        rc = make_scenario([SCENE, "--out", self.bag, "--frames", str(FRAMES), "--duration", "2",
                            "--quiet"])
        self.assertEqual(rc, 0)
        self.clouds = []
        self.sub = rospy.Subscriber("/camera/depth_registered/points", PointCloud2,
                                    self.clouds.append, queue_size=20)
        self.launch = subprocess.Popen(
            ["roslaunch", PLAYBACK, f"bag:={self.bag}", "start_delay_s:=3", "rate:=0.5"],
            stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)

    def tearDown(self):
        self.sub.unregister()
        if self.launch.poll() is None:
            self.launch.send_signal(signal.SIGINT)
            try:
                self.launch.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.launch.kill()
        shutil.rmtree(self.tmp, ignore_errors=True)

    def _depth_images(self):
        with rosbag.Bag(self.bag) as bag:
            return {m.header.stamp: np.frombuffer(m.data, dtype="<u2").reshape(m.height, m.width)
                    for _, m, _ in bag.read_messages(topics=["/camera/depth_registered/image_raw"])}

    def test_playback_publishes_clouds_matching_the_recorded_depth(self):
        deadline = time.time() + WAIT_S
        while len(self.clouds) < FRAMES and time.time() < deadline:
            time.sleep(0.1)
        self.assertGreaterEqual(len(self.clouds), 2, "fewer than 2 clouds on "
                                "/camera/depth_registered/points within %.0f s" % WAIT_S)
        depth = self._depth_images()
        for cloud in self.clouds:
            self.assertEqual(cloud.header.frame_id, "camera_rgb_optical_frame")
            self.assertEqual((cloud.width, cloud.height), (320, 240))
            self.assertEqual([f.name for f in cloud.fields][:3], ["x", "y", "z"])
            self.assertIn("rgb", [f.name for f in cloud.fields])
            self.assertIn(cloud.header.stamp, depth, "cloud stamp is not a recorded image stamp")
            self._check_points(cloud, depth[cloud.header.stamp])

    def _check_points(self, cloud, depth_mm):
        xyz = np.array(list(point_cloud2.read_points(cloud, ("x", "y", "z"))),
                       dtype=float).reshape(240, 320, 3)
        finite = np.isfinite(xyz[..., 2])
        np.testing.assert_array_equal(finite, depth_mm > 0)
        self.assertGreater(finite.mean(), 0.2)
        z = xyz[..., 2][finite]
        np.testing.assert_allclose(z, depth_mm[finite] / 1000.0, atol=1e-6)
        self.assertTrue(np.all((z >= 0.5) & (z <= 3.5)))
        fx = 160 / np.tan(np.radians(29))
        u = np.nonzero(finite)[1]
        np.testing.assert_allclose(xyz[..., 0][finite], (u - 159.5) * z / fx, atol=1e-4)


if __name__ == "__main__":
    rospy.init_node("playback_rostest")
    rostest.rosrun("scenario_sim", "playback_rostest", PlaybackLaunchTest)
