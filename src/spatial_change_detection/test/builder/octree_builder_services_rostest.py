#!/usr/bin/env python3
"""octree_builder_node as octomap_server's users see it: the GetOctomap services called under
octomap_msgs's own type name and MD5, ~clear_bbx, ~reset, the sensor model through a
dynamic_reconfigure client, the changed_cells cloud and the /diagnostics status. Bad requests get
an error and the node stays up."""
import os
import sys
import tempfile
import time
import unittest
from array import array

import dynamic_reconfigure.client
import rospy
import rostest
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Point, TransformStamped
from octomap_compat_msgs.srv import BoundingBoxQuery, GetOctomap
from octomap_file_tools.message import octree_from_message
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2
from std_srvs.srv import Empty

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from octomap_peer import OCTOMAP_MSGS_MD5, full_body_leaves, generate_octomap_msgs, logit  # noqa: E402

NODE = "/octree_builder"
RESOLUTION_M = 0.05
CAMERA_Z_M = 1.0  # world -> camera_link: 1 m up, axes aligned
WALL_X_M = 2.0
DEFAULT_MODEL = {"hit": 0.7, "miss": 0.4, "min": 0.12, "max": 0.97, "max_range": -1.0}


def wall_cloud():
    """A 1 m x 1 m wall 2 m in front of the camera (x forward), in camera_link."""
    points = [(WALL_X_M, -0.5 + 0.01 * i, -0.5 + 0.01 * j) for i in range(101) for j in range(101)]
    cloud = point_cloud2.create_cloud_xyz32(rospy.Header(frame_id="camera_link"), points)
    cloud.header.stamp = rospy.Time.now()
    return cloud


def body(msg):
    return array("b", msg.data).tobytes()  # rospy gives int8[] as a tuple of ints


class OctreeBuilderServices(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("octree_builder_services_test")
        cls.tmp = tempfile.TemporaryDirectory()
        cls.octomap_msgs = generate_octomap_msgs(cls.tmp.name)
        cls.tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id = "world"
        t.child_frame_id = "camera_link"
        t.transform.translation.z = CAMERA_Z_M
        t.transform.rotation.w = 1.0
        cls.tf.sendTransform(t)
        for name in ("octomap_binary", "octomap_full", NODE + "/reset", NODE + "/clear_bbx"):
            rospy.wait_for_service(name, timeout=30)
        srv = cls.octomap_msgs.srv
        cls.get_binary = rospy.ServiceProxy("octomap_binary", srv.GetOctomap)
        cls.get_full = rospy.ServiceProxy("octomap_full", srv.GetOctomap)
        cls.clear_bbx = rospy.ServiceProxy(NODE + "/clear_bbx", srv.BoundingBoxQuery)
        cls.reset = rospy.ServiceProxy(NODE + "/reset", Empty)
        cls.cloud_pub = rospy.Publisher("test_cloud", PointCloud2, queue_size=5)
        cls.waitFor(lambda: cls.cloud_pub.get_num_connections() > 0, "the node never subscribed to test_cloud")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    @staticmethod
    def waitFor(condition, what, timeout_s=20.0):
        deadline = time.time() + timeout_s
        while not condition():
            if time.time() > deadline:
                raise AssertionError(what)
            time.sleep(0.05)

    def leaves(self):
        msg = self.get_full().map
        return full_body_leaves(body(msg), msg.resolution)

    def insertWall(self):
        """Resets the map, publishes the wall until it is in the map. :returns: the map's leaves."""
        self.reset()
        self.cloud_pub.publish(wall_cloud())
        self.waitFor(lambda: any(lo > 0 for _, _, lo in self.leaves()), "the wall never reached the map")
        return self.leaves()

    def test_md5_sums_are_octomap_msgs(self):
        srv = self.octomap_msgs.srv
        self.assertEqual(srv.GetOctomap._type, "octomap_msgs/GetOctomap")
        for name, ours, theirs in (("GetOctomap", GetOctomap, srv.GetOctomap),
                                   ("BoundingBoxQuery", BoundingBoxQuery, srv.BoundingBoxQuery)):
            self.assertEqual(theirs._md5sum, OCTOMAP_MSGS_MD5[name], name)
            self.assertEqual(ours._md5sum, OCTOMAP_MSGS_MD5[name], name)
        self.assertEqual(self.octomap_msgs.msg.Octomap._md5sum, OCTOMAP_MSGS_MD5["Octomap"])

    def test_get_octomap_services_answer_an_octomap_msgs_client(self):
        self.insertWall()
        for proxy, binary in ((self.get_binary, True), (self.get_full, False)):
            msg = proxy().map
            self.assertEqual(msg._type, "octomap_msgs/Octomap")
            self.assertEqual(msg.binary, binary)
            self.assertEqual(msg.id, "OcTree")
            self.assertEqual(msg.header.frame_id, "world")
            tree = octree_from_message(msg)  # raises if the body does not parse
            self.assertAlmostEqual(tree.resolution, RESOLUTION_M)
            self.assertGreater(tree.size, 100)
        wall = [c for c, _, lo in self.leaves() if lo > 0]
        self.assertTrue(all(abs(c[0] - WALL_X_M) < RESOLUTION_M for c in wall), "occupied leaves off the wall")

    def test_reset_empties_the_map(self):
        self.insertWall()
        self.reset()
        self.assertEqual(octree_from_message(self.get_binary().map).size, 0)
        self.assertEqual(self.leaves(), [])

    def test_clear_bbx_forgets_the_box_and_keeps_the_rest(self):
        self.insertWall()
        srv = self.octomap_msgs.srv
        # The half of the wall at y < 0; corners off the voxel grid, so no voxel just touches a face.
        lo, hi = Point(1.01, -0.71, 0.31), Point(2.51, -0.01, 1.71)
        self.clear_bbx(srv.BoundingBoxQueryRequest(min=lo, max=hi))

        def touches_box(centre, edge):
            return all(c + edge / 2 > a and c - edge / 2 < b
                       for c, a, b in zip(centre, (lo.x, lo.y, lo.z), (hi.x, hi.y, hi.z)))

        leaves = self.leaves()
        self.assertFalse([c for c, e, _ in leaves if touches_box(c, e)], "leaves left inside the box")
        kept = [c for c, _, lo_odds in leaves if lo_odds > 0]
        self.assertGreater(len(kept), 100, "the wall outside the box must stay")
        self.assertTrue(all(c[1] > 0.0 for c in kept))

    def test_clear_bbx_with_min_above_max_is_refused_and_the_node_stays_up(self):
        leaves = self.insertWall()
        request = self.octomap_msgs.srv.BoundingBoxQueryRequest(min=Point(2.5, 0, 0), max=Point(1.0, 1, 2))
        with self.assertRaises(rospy.ServiceException) as raised:
            self.clear_bbx(request)
        self.assertIn("min must be <= max", str(raised.exception))
        self.assertIn("x: min 2.5", str(raised.exception))
        self.assertEqual(self.leaves(), leaves, "a refused request must not change the map")

    def test_reconfigure_hit_changes_the_log_odds_of_new_hits(self):
        client = dynamic_reconfigure.client.Client(NODE + "/sensor_model", timeout=20)
        try:
            self.assertAlmostEqual(client.get_configuration(timeout=10)["hit"], DEFAULT_MODEL["hit"])
            self.assertAlmostEqual(max(lo for _, _, lo in self.insertWall()), logit(0.7), places=4)
            config = client.update_configuration({"hit": 0.9})
            self.assertAlmostEqual(config["hit"], 0.9)
            self.assertAlmostEqual(rospy.get_param(NODE + "/sensor_model/hit"), 0.9)
            self.assertAlmostEqual(max(lo for _, _, lo in self.insertWall()), logit(0.9), places=4)
            # min above max: refused, the server reports the model still in force.
            config = client.update_configuration({"min": 0.99})
            self.assertAlmostEqual(config["min"], DEFAULT_MODEL["min"])
            self.assertAlmostEqual(config["hit"], 0.9)
            self.assertGreater(len(self.leaves()), 0, "the node must stay up")
        finally:
            client.update_configuration(DEFAULT_MODEL)
            client.close()

    def test_changed_cells_cloud_lists_what_an_integration_changed(self):
        clouds = []
        sub = rospy.Subscriber("changed_cells", PointCloud2, clouds.append)
        try:
            self.waitFor(lambda: sub.get_num_connections() > 0, "no connection to changed_cells")
            self.insertWall()
            self.waitFor(lambda: clouds, "no changed_cells cloud after a cloud")
            cloud = clouds[-1]
            self.assertEqual(cloud.header.frame_id, "world")
            self.assertEqual([f.name for f in cloud.fields], ["x", "y", "z", "occupied"])
            points = list(point_cloud2.read_points(cloud))
            occupied = [p for p in points if p[3] == 1.0]
            free = [p for p in points if p[3] == 0.0]
            self.assertEqual(len(occupied) + len(free), len(points))
            self.assertGreater(len(occupied), 300)  # 21 x 21 wall voxels at 5 cm
            self.assertTrue(all(abs(p[0] - WALL_X_M) < RESOLUTION_M for p in occupied))
            self.assertTrue(all(abs(p[2] - CAMERA_Z_M) < 0.55 for p in occupied))
            self.assertGreater(len(free), len(occupied))
            self.assertTrue(all(p[0] < WALL_X_M for p in free))
            # The same cloud again changes no voxel's state: an empty cloud.
            count = len(clouds)
            self.cloud_pub.publish(wall_cloud())
            self.waitFor(lambda: len(clouds) > count, "no changed_cells cloud after the second cloud")
            self.assertEqual(clouds[-1].width, 0)
        finally:
            sub.unregister()

    def test_diagnostics_count_the_integrated_clouds(self):
        statuses = []
        sub = rospy.Subscriber("/diagnostics", DiagnosticArray,
                               lambda m: statuses.extend(s for s in m.status if s.name.startswith(NODE)))
        try:
            self.waitFor(lambda: statuses, "no /diagnostics status from the builder")
            self.insertWall()   # ~reset restarts the count: 1 cloud (or more) since
            integrated = lambda: int({kv.key: kv.value for kv in statuses[-1].values}["integrated"])
            self.waitFor(lambda: integrated() >= 1, "the status never counted the wall's cloud")
            before = integrated()
            self.cloud_pub.publish(wall_cloud())
            self.waitFor(lambda: integrated() == before + 1, "the status never counted the second cloud")
            latest = statuses[-1]
            values = {kv.key: kv.value for kv in latest.values}
            self.assertEqual(int(values["dropped"]), 0)
            self.assertEqual(latest.level, DiagnosticStatus.OK)
            self.assertAlmostEqual(float(values["resolution_m"]), RESOLUTION_M)
        finally:
            sub.unregister()


if __name__ == "__main__":
    rostest.rosrun("spatial_change_detection", "octree_builder_services", OctreeBuilderServices)
