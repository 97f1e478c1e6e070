#!/usr/bin/env python3
"""octree_builder_node with integration_scheme projective (launched by builder_projective.test):
an organised optical-frame cloud gives the wall occupied, the space in front free and behind it
unknown, without a fallback WARN; an unorganised cloud is ray cast, with a WARN saying why."""
import math
import os
import sys
import time
import unittest
from array import array

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from octomap_compat_msgs.srv import GetOctomap
from rosgraph_msgs.msg import Log
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from octomap_peer import full_body_leaves  # noqa: E402

W, H, F, CX, CY = 64, 48, 50.0, 31.5, 23.5  # the depth camera's image and intrinsics [px]
CAMERA_Z_M = 1.0


def optical_points(depth_m, hole_every=13):
    """depth_image_proc's organised cloud of a wall at depth_m: row-major, NaN holes."""
    points = []
    for v in range(H):
        for u in range(W):
            if (u + 3 * v) % hole_every == 0:
                points.append((math.nan, math.nan, math.nan))
            else:
                points.append(((u - CX) * depth_m / F, (v - CY) * depth_m / F, depth_m))
    return points


class BuilderProjective(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("builder_projective_test")
        cls.logs = []
        cls.log_sub = rospy.Subscriber("/rosout", Log, lambda m: cls.logs.append(m), queue_size=200)
        cls.pub = rospy.Publisher("test_cloud", PointCloud2, queue_size=5)
        cls.static_tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id = "world"
        t.child_frame_id = "camera_optical"
        t.transform.translation.z = CAMERA_Z_M
        # Optical z forward = world x, optical x right = world -y, optical y down = world -z.
        t.transform.rotation.x, t.transform.rotation.y = -0.5, 0.5
        t.transform.rotation.z, t.transform.rotation.w = -0.5, 0.5
        cls.static_tf.sendTransform(t)
        rospy.wait_for_service("/octomap_full", timeout=30)
        for _ in range(100):
            if cls.pub.get_num_connections() > 0:
                break
            time.sleep(0.05)
        time.sleep(0.5)  # the static transform reached the node

    def send(self, points, organised):
        cloud = point_cloud2.create_cloud_xyz32(rospy.Header(frame_id="camera_optical", stamp=rospy.Time.now()), points)
        if organised:
            cloud.height, cloud.width = H, W
            cloud.row_step = W * cloud.point_step
        self.pub.publish(cloud)

    def leaves_when(self, predicate):
        get = rospy.ServiceProxy("/octomap_full", GetOctomap)
        leaves = []
        for _ in range(100):
            msg = get().map
            leaves = full_body_leaves(array("b", msg.data).tobytes(), msg.resolution)
            if predicate(leaves):
                return leaves
            time.sleep(0.1)
        return leaves

    def test_organised_cloud_is_projected_and_unorganised_is_ray_cast(self):
        self.send(optical_points(2.0), organised=True)
        leaves = self.leaves_when(lambda ls: any(lo > 0 for _c, _e, lo in ls))
        occupied = [c for c, _e, lo in leaves if lo > 0]
        free = [c for c, _e, lo in leaves if lo < 0]
        self.assertTrue(occupied, "the wall is not in the map")
        self.assertTrue(all(abs(c[0] - 2.0) < 0.1 for c in occupied), "occupied cells off the wall at x = 2 m")
        self.assertTrue(any(abs(c[0] - 1.0) < 0.1 and abs(c[2] - CAMERA_Z_M) < 0.1 for c in free),
                        "no free cell between the camera and the wall")
        self.assertFalse([c for c, _e, _lo in leaves if c[0] > 2.2], "cells behind the wall are known")
        fallbacks = [m.msg for m in self.logs if "is ray cast" in m.msg]
        self.assertFalse(fallbacks, fallbacks)

        self.send([p for p in optical_points(3.0) if not math.isnan(p[0])], organised=False)
        leaves = self.leaves_when(lambda ls: any(lo > 0 and abs(c[0] - 3.0) < 0.1 for c, _e, lo in ls))
        self.assertTrue(any(lo > 0 and abs(c[0] - 3.0) < 0.1 for c, _e, lo in leaves), "the unorganised wall is missing")
        for _ in range(50):
            if any("is ray cast" in m.msg for m in self.logs):
                break
            time.sleep(0.1)
        fallbacks = [m.msg for m in self.logs if "is ray cast" in m.msg]
        self.assertTrue(fallbacks, "no WARN about the ray-cast fallback")
        self.assertIn("not organised", fallbacks[0])


if __name__ == "__main__":
    rostest.rosrun("spatial_change_detection", "builder_projective", BuilderProjective)
