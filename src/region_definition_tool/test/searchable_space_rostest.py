#!/usr/bin/env python3
"""rostest: searchable_space_tool driven by InteractiveMarkerFeedback, saved/loaded via menu and service."""
import os
import tempfile
import unittest

import rospy
import rostest
from visualization_msgs.msg import Marker, MarkerArray
import yaml

from marker_driver import MarkerDriver, tool_files, wait_for

NS = "/searchable_space_tool"


class SearchableSpaceToolTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("searchable_space_rostest")
        cls.boxes = []
        rospy.Subscriber(NS + "/box", MarkerArray, cls.boxes.append)
        cls.driver = MarkerDriver(NS)
        cls.file, cls.load, cls.save = tool_files(NS)

    def _cube(self):
        if not self.boxes:
            return None
        return next(m for m in self.boxes[-1].markers if m.type == Marker.CUBE)

    def test_1_dragging_corners_reshapes_box_and_menu_saves_it(self):
        d = self.driver
        wait_for(lambda: self._cube(), what="box marker")
        d.drag("corner_a", (2.0, 1.5, 1.0))     # past the other corner on x and y: order is free
        d.drag("corner_b", (-1.0, -0.5, -0.2))
        cube = wait_for(lambda: (c := self._cube()) and abs(c.scale.x - 3.0) < 1e-6 and c, what="resized box")
        self.assertAlmostEqual(cube.scale.y, 2.0)
        self.assertAlmostEqual(cube.scale.z, 1.2)
        self.assertAlmostEqual(cube.pose.position.x, 0.5)

        d.select_menu("corner_a", "Save to file")
        saved = wait_for(lambda: os.path.exists(self.file) and yaml.safe_load(open(self.file)), what="file")
        self.assertEqual(saved, {"frame_id": "world", "min": [-1.0, -0.5, -0.2], "max": [2.0, 1.5, 1.0]})

    def test_2_load_moves_the_corners_and_bad_files_are_refused(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("frame_id: world\nmin: [0, 0, 0]\nmax: [4, 3, 2]\n")
        response = self.load(f.name)
        self.assertTrue(response.success, response.message)
        wait_for(lambda: self.driver.position("corner_b") == (4.0, 3.0, 2.0), what="corner_b moved by load")
        self.assertEqual(self.driver.position("corner_a"), (0.0, 0.0, 0.0))

        with open(f.name, "w") as bad:
            bad.write("frame_id: world\nmin: [0, 0, 0]\nmax: [4, 0, 2]\n")
        response = self.load(f.name)
        self.assertFalse(response.success)
        self.assertIn("max must be > min", response.message)

        out = f.name + ".out.yaml"
        self.assertTrue(self.save(out).success)  # the refused file changed nothing
        self.assertEqual(yaml.safe_load(open(out))["max"], [4.0, 3.0, 2.0])

    def test_3_flat_box_cannot_be_saved(self):
        self.driver.drag("corner_a", (0.0, 0.0, 2.0))  # same z as corner_b: a flat box
        wait_for(lambda: self.driver.position("corner_a") == (0.0, 0.0, 2.0), what="corner_a moved")
        response = self.save(tempfile.mktemp(suffix=".yaml"))
        self.assertFalse(response.success)
        self.assertIn("cannot save", response.message)


if __name__ == "__main__":
    rostest.rosrun("region_definition_tool", "searchable_space_tool", SearchableSpaceToolTest)
