#!/usr/bin/env python3
"""rostest: the detector's incremental cycles, on its own copy of the map from the builder's
deltas or on each decoded map, give the clusters of a full comparison of each map, live.

A room (1.6 x 1.0 x 1.0 m, 5 cm) with a wall at its back; the model also holds a box the clouds
never show (missing). The clouds show the wall and a box that moves twice (exceeding, then free
space where it stood), so the maps change in small parts between publications."""
import threading
import time
import unittest

import rospy
import rostest
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Header, String

from detector_test_common import octomap_msg
from octomap_compat_msgs.msg import Octomap
from scd_msgs.msg import InconsistencyArray, OctomapChanges

CAMERA = (-0.3, 0.5, 0.5)  # the launch file's world -> test_camera
MODEL_BOXES = [((1.45, 0.0, 0.0), (1.6, 1.0, 1.0)), ((0.9, 0.6, 0.5), (1.1, 0.85, 0.8))]
BOX_PLACES = [(0.30, 0.50), (0.55, 0.75), (0.40, 0.60)]  # y ranges of the moving box's front face


def face(x, y0, y1, z0, z1, step=0.02):
    """Points of a face at x [m] in world, given in the camera frame."""
    points = []
    y = y0
    while y <= y1:
        z = z0
        while z <= z1:
            points.append((x - CAMERA[0], y - CAMERA[1], z - CAMERA[2]))
            z += step
        y += step
    return points


def clusters(msg):
    return sorted((c.kind, round(c.volume, 9), c.cell_count, (c.center.x, c.center.y, c.center.z),
                   (c.min.x, c.min.y, c.min.z), (c.max.x, c.max.y, c.max.z)) for c in msg.inconsistencies)


class ByStamp:
    def __init__(self, topic):
        self.lock = threading.Lock()
        self.results = {}
        rospy.Subscriber(topic, InconsistencyArray, self.callback, queue_size=50)

    def callback(self, msg):
        with self.lock:
            self.results[msg.header.stamp.to_nsec()] = clusters(msg)


class Counter:
    def __init__(self, topic, msg_type):
        self.lock = threading.Lock()
        self.values = []
        rospy.Subscriber(topic, msg_type, self.callback, queue_size=50)

    def callback(self, msg):
        with self.lock:
            self.values.append(msg)


class DetectorIncremental(unittest.TestCase):
    def test_incremental_cycles_equal_full_comparisons(self):
        model_pub = rospy.Publisher("/model_octomap", Octomap, queue_size=1, latch=True)
        cloud_pub = rospy.Publisher("/test_cloud", PointCloud2, queue_size=5)
        incremental = ByStamp("/detector_incremental/inconsistencies")
        from_changes = ByStamp("/detector_changes/inconsistencies")
        full = ByStamp("/detector_full/inconsistencies")
        modes = Counter("/detector_incremental/compare_mode", String)
        changes_modes = Counter("/detector_changes/compare_mode", String)
        changes = Counter("/octomap_changes", OctomapChanges)
        model_pub.publish(octomap_msg(MODEL_BOXES, res=0.05, binary=False))
        deadline = time.time() + 20
        while cloud_pub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.1)
        time.sleep(2.0)  # the detectors have the model and the builder's first (full) changes
        wall = face(1.5, 0.0, 1.0, 0.0, 1.0)
        for y0, y1 in BOX_PLACES:
            cloud = wall + face(0.7, y0, y1, 0.0, 0.3)
            for _ in range(8):
                header = Header(frame_id="test_camera", stamp=rospy.Time.now())
                cloud_pub.publish(point_cloud2.create_cloud_xyz32(header, cloud))
                time.sleep(0.2)
        time.sleep(3.0)  # the last maps compared by both

        with incremental.lock, full.lock, from_changes.lock:
            common = sorted(set(incremental.results) & set(full.results))
            pairs = [(incremental.results[s], full.results[s]) for s in common]
            common_changes = sorted(set(from_changes.results) & set(full.results))
            pairs_changes = [(from_changes.results[s], full.results[s]) for s in common_changes]
        with modes.lock, changes_modes.lock:
            kinds = [m.data for m in modes.values]
            changes_kinds = [m.data for m in changes_modes.values]
        with changes.lock:
            boxes = sum(len(m.boxes) for m in changes.values)
            sequences = [m.sequence for m in changes.values]
        self.assertGreaterEqual(len(pairs), 5, "too few maps compared by both detectors")
        self.assertGreaterEqual(len(pairs_changes), 5, "too few maps compared by the decoding detectors")
        for i, (a, b) in enumerate(pairs):
            self.assertEqual(a, b, "map %d of %d: delta copy (incremental) and full comparison differ" % (i, len(pairs)))
        for i, (a, b) in enumerate(pairs_changes):
            self.assertEqual(a, b, "map %d of %d: incremental and full comparison differ" % (i, len(pairs_changes)))
        # Not vacuous: the clusters changed over the pass, and most cycles were incremental.
        self.assertGreater(len({str(b) for _, b in pairs}), 2)
        self.assertTrue(any(kind == 0 for kind, *_ in pairs[-1][1]), "no exceeding cluster at the end")
        self.assertTrue(any(kind == 1 for kind, *_ in pairs[-1][1]), "no missing cluster at the end: %s" % (pairs[-1][1],))
        self.assertGreaterEqual(kinds.count("incremental"), 5, kinds)
        self.assertGreaterEqual(changes_kinds.count("incremental"), 5, changes_kinds)
        self.assertGreater(boxes, 0)
        self.assertEqual(sequences, sorted(sequences))


if __name__ == "__main__":
    rospy.init_node("detector_incremental_test")
    rostest.rosrun("spatial_change_detection", "incremental_vs_full", DetectorIncremental)
