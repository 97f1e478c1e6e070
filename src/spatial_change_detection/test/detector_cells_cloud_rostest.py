#!/usr/bin/env python3
"""detector_node's inconsistent_cells PointCloud2 (latched, built only for listeners) and ~fixed_frame."""
import os
import sys
import unittest

import rospy
import rostest
from octomap_compat_msgs.msg import Octomap
from scd_msgs.msg import Inconsistency, InconsistencyArray
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2, PointField

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from detector_test_common import LastMessage, octomap_msg  # noqa: E402

RES = 0.05
BOX_A = ((0.2, 0.2, 0.0), (0.4, 0.4, 0.2))  # in the model only: missing
BOX_B = ((1.0, 0.5, 0.0), (1.2, 0.7, 0.3))  # in the target only: exceeding
FIELDS = [("x", PointField.FLOAT32), ("y", PointField.FLOAT32), ("z", PointField.FLOAT32),
          ("rgb", PointField.FLOAT32), ("kind", PointField.UINT8), ("cluster", PointField.UINT32),
          ("size_m", PointField.FLOAT32)]


def latched(topic):
    return rospy.Publisher(topic, Octomap, queue_size=1, latch=True)


class DetectorCellsCloud(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("detector_cells_cloud_rostest")
        cls.out = LastMessage("/detector/inconsistencies", InconsistencyArray)
        cls.target_pub = latched("/target_octomap")
        cls.model_pub = latched("/model_octomap")
        cls.model_pub.publish(octomap_msg([BOX_A], RES))
        cls.target_pub.publish(octomap_msg([BOX_B], RES, stamp_s=1.0))

    def check_cloud_matches(self, cloud, msg):
        self.assertEqual([(f.name, f.datatype) for f in cloud.fields], FIELDS)
        self.assertEqual((cloud.header.frame_id, cloud.header.stamp), (msg.header.frame_id, msg.header.stamp))
        points = list(point_cloud2.read_points(cloud, field_names=("x", "y", "z", "kind", "cluster", "size_m")))
        self.assertEqual(len(points), cloud.width)
        self.assertEqual({p[4] for p in points}, set(range(len(msg.inconsistencies))))
        for index, item in enumerate(msg.inconsistencies):
            mine = [p for p in points if p[4] == index]
            kind = 0 if item.kind == Inconsistency.EXCEEDING else 1
            self.assertTrue(all(p[3] == kind for p in mine))
            self.assertAlmostEqual(sum(p[5] ** 3 for p in mine), item.volume, delta=1e-6)
            for p in mine:
                self.assertTrue(item.min.x < p[0] < item.max.x and item.min.z < p[2] < item.max.z)

    def test_1_a_late_subscriber_gets_the_current_cells(self):
        msg = self.out.wait_for(lambda m: len(m.inconsistencies) == 2)
        self.assertIsNotNone(msg, "no InconsistencyArray with two clusters")
        cloud = rospy.wait_for_message("/detector/inconsistent_cells", PointCloud2, timeout=10)
        self.check_cloud_matches(cloud, msg)

    def test_2_the_cloud_follows_a_new_target(self):
        cells = LastMessage("/detector/inconsistent_cells", PointCloud2)
        self.assertIsNotNone(cells.wait_for(lambda c: c.width > 0))
        moved = ((0.6, 0.5, 0.0), (0.8, 0.7, 0.3))
        self.target_pub.publish(octomap_msg([moved], RES, stamp_s=2.0))
        msg = self.out.wait_for(lambda m: m.header.stamp.to_sec() == 2.0)
        cloud = cells.wait_for(lambda c: c.header.stamp.to_sec() == 2.0)
        self.assertIsNotNone(cloud, "no cloud for the new target")
        self.check_cloud_matches(cloud, msg)

    def test_3_fixed_frame_map_takes_map_trees_and_refuses_others(self):
        out = LastMessage("/detector_map/inconsistencies", InconsistencyArray)
        model, target = latched("/map/model_octomap"), latched("/map/target_octomap")
        model.publish(octomap_msg([BOX_A], RES, frame="map"))
        target.publish(octomap_msg([BOX_B], RES, frame="map", stamp_s=1.0))
        msg = out.wait_for(lambda m: len(m.inconsistencies) == 2)
        self.assertIsNotNone(msg, "fixed_frame map: no detection on map trees")
        self.assertEqual(msg.header.frame_id, "map")
        count = out.count
        model.publish(octomap_msg([BOX_A], RES, frame="world"))
        target.publish(octomap_msg([BOX_B], RES, frame="world", stamp_s=2.0))
        self.assertIsNone(out.wait_for(lambda m: True, after_count=count, timeout_s=2.0),
                          "trees outside ~fixed_frame were compared")
        model.publish(octomap_msg([BOX_A], RES, frame="map"))
        target.publish(octomap_msg([BOX_B], RES, frame="map", stamp_s=3.0))
        self.assertIsNotNone(out.wait_for(lambda m: m.header.stamp.to_sec() == 3.0, after_count=count),
                             "detector_node stopped answering after trees in the wrong frame")


if __name__ == "__main__":
    rostest.rosrun("spatial_change_detection", "detector_cells_cloud_rostest", DetectorCellsCloud)
