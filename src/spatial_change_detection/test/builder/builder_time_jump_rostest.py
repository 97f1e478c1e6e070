#!/usr/bin/env python3
"""octree_builder_node after a jump back in ROS time (a looping bag under use_sim_time): the
first clouds after the jump are integrated, not lost to TF_OLD_DATA for a tf cache length."""
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from octomap_compat_msgs.msg import Octomap
from rosgraph_msgs.msg import Clock, Log
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2

PERIOD_S = 0.1       # one tf + cloud per 0.1 s of sim time (played as fast)
LOOP_START_S = 100.0
LOOP_LENGTH_S = 15.0  # longer than tf2's 10 s cache: the data after the wrap is "old" to it


class BuilderTimeJump(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("builder_time_jump_test")
        cls.clock = rospy.Publisher("/clock", Clock, queue_size=10, latch=True)
        cls.clock.publish(Clock(clock=rospy.Time.from_sec(LOOP_START_S)))
        cls.tf = tf2_ros.TransformBroadcaster()
        cls.cloud = rospy.Publisher("/loop_cloud", PointCloud2, queue_size=50)
        cls.maps = []
        cls.logs = []
        rospy.Subscriber("/octomap_binary", Octomap, lambda m: cls.maps.append(m.header.stamp.to_sec()), queue_size=500)
        rospy.Subscriber("/rosout", Log, lambda m: cls.logs.append(m.msg), queue_size=500)
        deadline = time.time() + 30
        while cls.cloud.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.1)
        time.sleep(0.5)

    def transform(self, t_s, x_m):
        tr = TransformStamped()
        tr.header.stamp = rospy.Time.from_sec(t_s)
        tr.header.frame_id = "world"
        tr.child_frame_id = "camera_link"
        tr.transform.translation.x = x_m
        tr.transform.translation.z = 1.0
        tr.transform.rotation.w = 1.0
        return tr

    def step(self, t_s, x_m, straggler=False):
        stamp = rospy.Time.from_sec(t_s)
        self.clock.publish(Clock(clock=stamp))
        if straggler:
            # A tf message of the previous pass delivered after the clock went back (rosbag
            # play's queues): tf2's listener has just cleared, and this becomes its newest data.
            time.sleep(0.02)
            self.tf.sendTransform(self.transform(LOOP_START_S + LOOP_LENGTH_S, 2.0))
            time.sleep(0.02)
        self.tf.sendTransform(self.transform(t_s, x_m))
        points = [(2.0, -0.5 + 0.05 * i, -0.5 + 0.05 * j) for i in range(21) for j in range(21)]
        cloud = point_cloud2.create_cloud_xyz32(rospy.Header(frame_id="camera_link", stamp=stamp), points)
        time.sleep(0.01)
        self.cloud.publish(cloud)
        time.sleep(0.04)

    def play_loop(self, wrap=False):
        n = int(LOOP_LENGTH_S / PERIOD_S)
        for k in range(n + 1):
            # The robot drives 2 m along the loop: the wrap is also a 2 m jump in its pose.
            self.step(LOOP_START_S + k * PERIOD_S, 2.0 * k / n, straggler=wrap and k == 0)

    def test_clouds_after_a_jump_back_are_integrated_at_once(self):
        self.play_loop()
        time.sleep(0.5)
        self.assertTrue(self.maps and max(self.maps) > LOOP_START_S + LOOP_LENGTH_S - 1.0,
                        "the first pass was not integrated")
        before = len(self.maps)
        self.play_loop(wrap=True)  # the bag wraps: time goes back 15 s
        time.sleep(0.5)
        second = [s for s in self.maps[before:] if s < LOOP_START_S + LOOP_LENGTH_S - 0.5]
        self.assertTrue(second, "no cloud of the second pass was integrated")
        # "At once": the builder may lose the cloud of the wrap itself, not a cache length.
        self.assertLess(min(second), LOOP_START_S + 1.0,
                        "the first cloud integrated after the jump is from t=%.1f s" % min(second))
        self.assertGreaterEqual(len(second), int(LOOP_LENGTH_S / PERIOD_S) - 10)
        self.assertTrue(any("time jumped back" in m for m in self.logs), "no WARN about the jump back")


if __name__ == "__main__":
    rostest.rosrun("spatial_change_detection", "builder_time_jump", BuilderTimeJump)
