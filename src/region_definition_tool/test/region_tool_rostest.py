#!/usr/bin/env python3
"""rostest: region_tool driven by InteractiveMarkerFeedback (pose updates, menu selections)."""
import os
import tempfile
import unittest

import rospy
import rostest
import yaml

from marker_driver import MarkerDriver, tool_files, wait_for

NS = "/region_tool"


def regions_param():
    return rospy.get_param("/regions/regions", None) if rospy.has_param("/regions") else None


def close(a, b, tol=1e-6):
    return len(a) == len(b) and all(abs(x - y) <= tol for x, y in zip(a, b))


class RegionToolTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("region_tool_rostest")
        cls.driver = MarkerDriver(NS)
        cls.file, cls.load, cls.save = tool_files(NS)

    def test_1_add_move_scale_state_duplicate_delete_save(self):
        d = self.driver
        self.assertEqual(rospy.get_param("/regions/regions"), {})
        self.assertEqual(rospy.get_param("/regions/frame_id"), "world")

        d.select_menu("region_tool", "Add region")
        r1 = wait_for(lambda: (regions_param() or {}).get("region_1"), what="region_1 param")
        self.assertEqual(r1["state"], "free")
        self.assertTrue(close(r1["size"], [0.6, 0.4, 0.3]))
        wait_for(lambda: d.marker("corner:region_1"), what="corner marker")

        d.drag("center:region_1", (1.0, 2.0, 0.5))
        wait_for(lambda: close(regions_param()["region_1"]["center"], [1.0, 2.0, 0.5]), what="moved centre")
        wait_for(lambda: close(d.position("corner:region_1"), (1.3, 2.2, 0.65), 1e-4),
                 what="corner handle following the centre")

        # Scaling: min corner (0.7, 1.8, 0.35) stays, max goes to the dragged corner.
        d.drag("corner:region_1", (1.7, 2.4, 0.85))
        wait_for(lambda: close(regions_param()["region_1"]["size"], [1.0, 0.6, 0.5], 1e-4), what="scaled size")
        self.assertTrue(close(regions_param()["region_1"]["center"], [1.2, 2.1, 0.6], 1e-4))

        d.select_menu("center:region_1", "Mark occupied")
        wait_for(lambda: regions_param()["region_1"]["state"] == "occupied", what="occupied state")
        red = wait_for(lambda: self._box_colour("center:region_1"), what="box colour")
        self.assertGreater(red.r, 0.8)
        self.assertLess(red.g, 0.2)

        d.select_menu("corner:region_1", "Duplicate")
        r2 = wait_for(lambda: regions_param().get("region_2"), what="duplicate")
        self.assertEqual(r2["state"], "occupied")
        self.assertTrue(close(r2["size"], [1.0, 0.6, 0.5], 1e-4))
        self.assertTrue(close(r2["center"], [2.2, 2.1, 0.6], 1e-4))

        d.select_menu("center:region_1", "Delete")
        wait_for(lambda: "region_1" not in regions_param(), what="deleted region_1")
        wait_for(lambda: d.marker("center:region_1") is None, what="erased marker")

        d.select_menu("center:region_2", "Save to file")
        saved = wait_for(lambda: os.path.exists(self.file) and yaml.safe_load(open(self.file)), what="saved file")
        self.assertEqual(saved, rospy.get_param("/regions"))

    def _box_colour(self, name):
        marker = self.driver.marker(name)
        if marker is None:
            return None
        colour = marker.controls[0].markers[0].color
        return colour if colour.r > 0.8 else None

    def test_2_load_replaces_params_and_bad_file_changes_nothing(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("frame_id: world\nregions:\n  slot_a: {name: A, center: [0, 0, 1], size: [1, 1, 1], state: free}\n")
        response = self.load(f.name)
        self.assertTrue(response.success, response.message)
        self.assertEqual(list(rospy.get_param("/regions/regions")), ["slot_a"])
        wait_for(lambda: self.driver.marker("center:slot_a"), what="loaded marker")
        self.assertIsNone(self.driver.marker("center:region_2"))

        with open(f.name, "w") as bad:
            bad.write("regions:\n  slot_b: {center: [0, 0, 1], size: [1, -1, 1], state: free}\n")
        response = self.load(f.name)
        self.assertFalse(response.success)
        self.assertIn("slot_b", response.message)
        self.assertEqual(list(rospy.get_param("/regions/regions")), ["slot_a"])

        out = f.name + ".saved.yaml"
        self.assertTrue(self.save(out).success)
        self.assertEqual(yaml.safe_load(open(out))["regions"]["slot_a"]["center"], [0.0, 0.0, 1.0])

    def test_3_feedback_for_unknown_marker_is_ignored(self):
        self.driver.first_seen["center:nope"] = 0.0
        self.driver.pub.publish(self.driver._feedback("center:nope", 1, (0, 0, 0)))
        self.assertTrue(self.save("").success)  # node still answers


if __name__ == "__main__":
    rostest.rosrun("region_definition_tool", "region_tool", RegionToolTest)
