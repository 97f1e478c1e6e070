#!/usr/bin/env python3
"""octree_builder_node under faults: a tf jump is refused and counted, ~save stays inside
~save_dir, a read-only folder gives a clear error, a SIGKILL during a save keeps the old file."""
import os
import random
import subprocess
import sys
import threading
import time
import unittest
import xmlrpc.client
from array import array

import rosgraph
import rosnode
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from octomap_compat_msgs.srv import GetOctomap
from rosgraph_msgs.msg import Log
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2
from std_srvs.srv import Trigger

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from octomap_peer import full_body_leaves  # noqa: E402

WALL_X_M = 2.0  # the wall is this far in front of the camera (x forward)
JUMP_M = 1.0


def wall_points():
    return [(WALL_X_M, -0.5 + 0.02 * i, -0.5 + 0.02 * j) for i in range(51) for j in range(51)]


class BuilderFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("builder_faults_test")
        cls.dir = rospy.get_param("~dir")
        for sub in ("allowed", "outside", "readonly", "kill"):
            os.makedirs(os.path.join(cls.dir, sub), exist_ok=True)
        cls.tf = tf2_ros.TransformBroadcaster()
        cls.static_tf = tf2_ros.StaticTransformBroadcaster()
        cls.logs = []
        cls.sub = rospy.Subscriber("/rosout", Log, lambda m: cls.logs.append(m), queue_size=200)
        cls.pubs = {n: rospy.Publisher(n + "_cloud", PointCloud2, queue_size=20) for n in ("jump", "readonly", "kill")}
        for node in ("builder_jump", "builder_readonly", "builder_kill"):
            rospy.wait_for_service("/%s/save" % node, timeout=30)
        time.sleep(1.0)  # publishers connected

    def transform(self, stamp, x, child="camera_link"):
        t = TransformStamped()
        t.header.stamp = stamp
        t.header.frame_id = "world"
        t.child_frame_id = child
        t.transform.translation.x = x
        t.transform.translation.z = 1.0
        t.transform.rotation.w = 1.0
        return t

    def send_cloud(self, topic, points, frame="camera_link", stamp=None):
        cloud = point_cloud2.create_cloud_xyz32(rospy.Header(frame_id=frame), points)
        cloud.header.stamp = stamp or rospy.Time.now()
        self.pubs[topic].publish(cloud)

    def save(self, node):
        return rospy.ServiceProxy("/%s/save" % node, Trigger)()

    def test_jump_in_pose_is_refused_counted_and_not_in_the_map(self):
        # 8 clouds at x = 0, one where tf says the sensor is 1 m further, 4 more at x = 0.
        xs = [0.0] * 8 + [JUMP_M] + [0.0] * 4
        for k, x in enumerate(xs):
            stamp = rospy.Time.now()
            self.tf.sendTransform(self.transform(stamp, x, "jump_camera"))
            rospy.sleep(0.05)
            self.send_cloud("jump", wall_points(), "jump_camera", stamp)
            rospy.sleep(1.2 if k in (8, 9) else 0.15)  # the node throttles its WARN to 1 s
        rospy.sleep(1.0)
        get = rospy.ServiceProxy("/jump_full", GetOctomap)
        rospy.wait_for_service("/jump_full", timeout=10)
        msg = get().map
        leaves = full_body_leaves(array("b", msg.data).tobytes(), msg.resolution)
        occupied_x = [c[0] for c, _edge, log_odds in leaves if log_odds > 0]
        self.assertTrue(occupied_x, "the wall is not in the map at all")
        self.assertLess(max(occupied_x), WALL_X_M + 0.3, "the jumped cloud was integrated (wall copy at x = 3 m)")
        refusals = [m.msg for m in self.logs if m.name == "/builder_jump" and "refused" in m.msg]
        self.assertTrue(refusals, "no WARN about the refused cloud")
        self.assertIn("jumped 1.00 m", refusals[0])
        # The jump there and the jump back: two clouds refused, the rest integrated.
        self.assertTrue(any("refused 2 cloud(s)" in r for r in refusals), refusals)
        self.assertFalse(any("refused 3 cloud(s)" in r for r in refusals), refusals)

    def test_save_path_is_confined_to_save_dir(self):
        allowed, outside = os.path.join(self.dir, "allowed"), os.path.join(self.dir, "outside")
        secret = os.path.join(outside, "precious.ot")
        with open(secret, "w") as f:
            f.write("precious")
        os.symlink(secret, os.path.join(allowed, "link.ot"))
        for path in ("../outside/new.ot", secret, os.path.join(outside, "new.ot"), "link.ot", "/etc/x.ot"):
            rospy.set_param("/builder_jump/save_path", path)
            response = self.save("builder_jump")
            self.assertFalse(response.success, "%s was accepted" % path)
            self.assertIn("refused", response.message)
        with open(secret) as f:
            self.assertEqual(f.read(), "precious")
        self.assertEqual(os.listdir(outside), ["precious.ot"])
        for path in ("inside.ot", os.path.join(allowed, "inside_abs.bt")):
            rospy.set_param("/builder_jump/save_path", path)
            response = self.save("builder_jump")
            self.assertTrue(response.success, response.message)
            self.assertTrue(os.path.isfile(os.path.join(allowed, os.path.basename(path))))

    def test_read_only_folder_gives_a_clear_error_and_keeps_the_old_file(self):
        folder = os.path.join(self.dir, "readonly")
        target = os.path.join(folder, "map.bt")
        with open(target, "wb") as f:
            f.write(b"old map")
        os.chmod(target, 0o644)
        if os.geteuid() == 0:  # the node runs as nobody (as_nobody): the folder is its own
            os.chown(folder, 65534, 65534)
        os.chmod(folder, 0o555)
        try:
            response = self.save("builder_readonly")
        finally:
            os.chmod(folder, 0o755)
        self.assertFalse(response.success)
        self.assertIn("Permission denied", response.message)
        self.assertIn("old file is kept", response.message)
        with open(target, "rb") as f:
            self.assertEqual(f.read(), b"old map")
        self.assertEqual(os.listdir(folder), ["map.bt"])
        response = self.save("builder_readonly")  # the node is still there, and now it can write
        self.assertTrue(response.success, response.message)

    def test_sigkill_during_a_save_keeps_the_old_file(self):
        folder = os.path.join(self.dir, "kill")
        target = os.path.join(folder, "map.ot")
        stamp = rospy.Time.now()
        self.static_tf.sendTransform(self.transform(stamp, 0.0, "kill_camera"))
        self.send_cloud("kill", wall_points(), "kill_camera")
        rospy.sleep(1.0)
        self.assertTrue(self.save("builder_kill").success)
        with open(target, "rb") as f:
            old = f.read()
        # A map big enough that writing it takes a while: random points in a 2 m cube at 1 cm.
        rng = random.Random(1)
        for _ in range(3):
            self.send_cloud("kill", [(rng.uniform(1, 3), rng.uniform(-1, 1), rng.uniform(-1, 1)) for _ in range(40000)],
                            "kill_camera")
            rospy.sleep(1.0)
        pid = xmlrpc.client.ServerProxy(rosnode.get_api_uri(rosgraph.Master("/t"), "/builder_kill")).getPid("/t")[2]
        threading.Thread(target=lambda: self._save_quietly("builder_kill"), daemon=True).start()
        deadline = time.time() + 30.0
        tmp = None
        while tmp is None and time.time() < deadline:
            tmp = next((n for n in os.listdir(folder) if ".tmp." in n), None)
        self.assertIsNotNone(tmp, "the save never started")
        os.kill(pid, 9)
        time.sleep(0.5)
        self.assertIn(tmp, os.listdir(folder), "the save had finished before the kill: no test")
        size = os.path.getsize(os.path.join(folder, tmp))
        with open(target, "rb") as f:
            self.assertEqual(f.read(), old, "the old map was damaged (the kill came %d bytes into the save)" % size)

    def _save_quietly(self, node):
        try:
            self.save(node)
        except (rospy.ServiceException, rospy.ROSException):
            pass  # the node was killed mid-call


if __name__ == "__main__":
    rostest.rosrun("spatial_change_detection", "builder_faults", BuilderFaults)
