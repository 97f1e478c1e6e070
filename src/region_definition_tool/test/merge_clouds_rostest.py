#!/usr/bin/env python3
"""rostest: merge_clouds run on a generated bag writes a PCD and latches the same cloud."""
import os
import subprocess
import tempfile
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import PointCloud2

import bag_fixtures
from marker_driver import wait_for
from region_definition_tool.msg_conv import cloud_to_xyz
from scd_common.pcd import read_pcd_xyz


class MergeCloudsTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="merge_clouds_rostest_")
        self.procs = []

    def tearDown(self):
        for proc in self.procs:
            proc.terminate()
            proc.wait(timeout=10)

    def _run(self, *args, topic):
        received = []
        sub = rospy.Subscriber(topic, PointCloud2, received.append)
        proc = subprocess.Popen(["rosrun", "region_definition_tool", "merge_clouds", *args,
                                 f"--topic={topic}", f"__name:=merge_{len(self.procs)}"],
                                stderr=subprocess.DEVNULL)
        self.procs.append(proc)
        msg = wait_for(lambda: received and received[0], timeout_s=60, what=f"latched cloud on {topic}")
        sub.unregister()
        return msg, proc

    def test_bag_to_pcd_and_latched_cloud(self):
        bag, pcd = os.path.join(self.tmp, "floor.bag"), os.path.join(self.tmp, "merged.pcd")
        bag_fixtures.write_floor_bag(bag, with_cloud=True)
        msg, _ = self._run(bag, "-o", pcd, "--voxel-size-m=0.05", "--pixel-stride=2", topic="/merged_a")
        self.assertEqual(msg.header.frame_id, "world")
        published = cloud_to_xyz(msg)
        saved = read_pcd_xyz(pcd)
        self.assertEqual(len(published), len(saved))
        self.assertTrue(np.allclose(published, saved, atol=1e-5))
        self.assertTrue(np.allclose(saved[:, 2], 0.0, atol=1e-3))  # floor at world z = 0
        self.assertGreater(len(saved), 50)

        # The saved PCD can be published again without the bag (backdrop for later sessions).
        again, _ = self._run("--pcd", pcd, topic="/merged_b")
        self.assertEqual(again.width, msg.width)

    def test_bag_without_clouds_fails_with_message(self):
        empty = os.path.join(self.tmp, "empty.bag")
        import rosbag
        rosbag.Bag(empty, "w").close()
        result = subprocess.run(["rosrun", "region_definition_tool", "merge_clouds", empty, "--no-publish"],
                                capture_output=True, text=True, timeout=60)
        self.assertEqual(result.returncode, 1)
        self.assertIn("no PointCloud2 or depth image topics", result.stderr)


if __name__ == "__main__":
    rospy.init_node("merge_clouds_rostest")
    rostest.rosrun("region_definition_tool", "merge_clouds", MergeCloudsTest)
