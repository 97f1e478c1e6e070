#!/usr/bin/python3
"""A real map goes file -> file2octomap_msg -> topic -> octomap_msg2file -> file, unchanged."""
import os
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from octomap_compat_msgs.msg import Octomap

sys.path.insert(0, os.path.dirname(__file__))
import fixture_tool  # noqa: E402
from octomap_file_tools.octree_file import read_octree_file  # noqa: E402


def start(*args):
    return subprocess.Popen(["rosrun", "octomap_file_tools", *args], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)


def wait_for_file(path, process, timeout_s=30.0):
    deadline = time.time() + timeout_s
    while time.time() < deadline and process.poll() is None:
        time.sleep(0.1)
    return process.poll() is not None and os.path.isfile(path)


class FileToolsRoundTrip(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("file_tools_roundtrip_test")
        cls.dir = tempfile.mkdtemp(prefix="file_tools_rt_")
        fixture_tool.run("write", cls.dir)
        cls.processes = []

    @classmethod
    def tearDownClass(cls):
        for process in cls.processes:
            if process.poll() is None:
                process.terminate()
                process.wait(10)

    def relay(self, source, target, topic):
        """Publish `source` on `topic`, save whatever arrives to `target` (--once)."""
        saver = start("octomap_msg2file", target, "--topic", topic, "--once")
        self.processes.append(saver)
        publisher = start("file2octomap_msg", source, "--topic", topic, "--frame-id", "world")
        self.processes.append(publisher)
        self.assertTrue(wait_for_file(target, saver), "octomap_msg2file saved nothing: " + saver.stderr.read())
        self.assertEqual(saver.returncode, 0)

    def test_binary_map_round_trips_byte_exact(self):
        source, target = os.path.join(self.dir, "scene.bt"), os.path.join(self.dir, "out.bt")
        self.relay(source, target, "/rt/binary")
        self.assertEqual(read_octree_file(target), read_octree_file(source))
        self.assertEqual(fixture_tool.check(target), fixture_tool.check(source))

    def test_full_map_round_trips_byte_exact(self):
        source, target = os.path.join(self.dir, "scene.ot"), os.path.join(self.dir, "out.ot")
        self.relay(source, target, "/rt/full")
        self.assertEqual(read_octree_file(target), read_octree_file(source))
        self.assertEqual(fixture_tool.run("leaves", target), fixture_tool.run("leaves", source))

    def test_binary_message_saved_as_ot_is_converted_and_loads(self):
        source, target = os.path.join(self.dir, "scene.bt"), os.path.join(self.dir, "converted.ot")
        self.relay(source, target, "/rt/convert")
        self.assertEqual(fixture_tool.run("leaves", target), fixture_tool.run("leaves", source))

    def test_malformed_message_is_logged_and_next_map_still_saved(self):
        target = os.path.join(self.dir, "after_bad.bt")
        saver = start("octomap_msg2file", target, "--topic", "/rt/bad", "--once")
        self.processes.append(saver)
        publisher = rospy.Publisher("/rt/bad", Octomap, queue_size=2, latch=False)
        deadline = time.time() + 20
        while publisher.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.1)
        publisher.publish(Octomap(binary=True, id="OcTree", resolution=0.05, data=[3, 0]))
        time.sleep(1.0)
        self.assertIsNone(saver.poll(), "octomap_msg2file died on a malformed map")
        self.assertFalse(os.path.exists(target), "a malformed map produced an output file")
        good = read_octree_file(os.path.join(self.dir, "scene.bt"))
        from octomap_file_tools.message import message_from_octree
        publisher.publish(message_from_octree(good, "world", rospy.Time.now()))
        self.assertTrue(wait_for_file(target, saver))
        self.assertIn("not saved", saver.stderr.read())
        self.assertEqual(read_octree_file(target), good)

    def test_unreadable_file_makes_file2octomap_msg_exit_with_a_clear_error(self):
        bad = os.path.join(self.dir, "bad.bt")
        with open(bad, "wb") as stream:
            stream.write(b"# Octomap OcTree binary file\nid OcTree\nsize 5\nres 0.1\ndata\n\x03")
        process = start("file2octomap_msg", bad, "--topic", "/rt/unused")
        self.processes.append(process)
        self.assertEqual(process.wait(30), 1)
        self.assertIn("truncated", process.stderr.read())


if __name__ == "__main__":
    rostest.rosrun("octomap_file_tools", "file_tools_roundtrip", FileToolsRoundTrip)
