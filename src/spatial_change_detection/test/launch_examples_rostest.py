#!/usr/bin/env python3
"""Launches each documented detector example command and checks the detector gets its maps.

Examples are the `roslaunch launch/detect.launch ...` and `launch/demo.launch ...` lines of the
launch files' comments and of the READMEs. They run as written, from a directory holding the files
they name (model.bt, target.ot, ...: small octrees from the pure-Python encoder; config -> the
workspace's), with two changes: `rviz:=true` becomes false (no display here) and `...`, a
placeholder value, becomes a target file (a bare `...` marks prose, skipped). An example that names a target_topic and no target_file runs
beside the build_octree.launch example playing a short simulated bag, as its comment says. Passing
means the detector published a cycle whose target_id is the example's target topic: it got a
model and a target on the topics the example names.
"""
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from scd_msgs.msg import InconsistencyArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import octree_files  # noqa: E402

WS = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", ".."))
EXAMPLE = re.compile(r"roslaunch launch/(?:detect|demo)\.launch[^`\n#]*")
BUILDER = re.compile(r"roslaunch launch/build_octree\.launch[^`\n#]*")
CYCLE_TIMEOUT_S = 60.0


def documented(pattern):
    """Example commands, in file order, without [optional] parts; each once."""
    files = sorted(glob.glob(os.path.join(WS, "launch", "*.launch")))
    files += [os.path.join(WS, "README.md")] + sorted(glob.glob(os.path.join(WS, "src", "*", "README.md")))
    found = []
    for path in files:
        with open(path) as f:
            for match in pattern.findall(f.read()):
                command = re.sub(r"\[[^\]]*\]", "", match).replace("-->", "").strip()
                if " ... " in command + " ":
                    continue  # prose ("demo.launch ... rviz:=true"), not a command
                if command not in found:
                    found.append(command)
    return found


def concrete(command, directory):
    """The command's words with paths made real in `directory`."""
    command = command.replace("/tmp/", directory + "/").replace("$(pwd)", directory).replace("$PWD", directory)
    words = command.split()[1:]  # drop "roslaunch"
    words = [w.replace("...", os.path.join(directory, "target.ot")) for w in words]
    return ["rviz:=false" if w == "rviz:=true" else w for w in words]


def arg(words, name, default=""):
    for w in words:
        if w.startswith(name + ":="):
            return w.split(":=", 1)[1]
    return default


def write_inputs(directory):
    room = ((0.0, 0.0, 0.0), (1.6, 1.0, 1.0))
    box = ((0.4, 0.4, 0.0), (0.6, 0.6, 0.2))
    for name, boxes in (("model", [box]), ("before", [box]), ("target", []), ("after", [])):
        for ext in (".bt", ".ot"):
            voxels = octree_files.voxels_in_box(0.05, room[0], room[1], False, {})
            for lo, hi in boxes:
                octree_files.voxels_in_box(0.05, lo, hi, True, voxels)
            octree_files.write_tree(os.path.join(directory, name + ext), 0.05, voxels)
    # The README's examples on `make demo`'s output name demo_output/before.ot and after.ot.
    os.makedirs(os.path.join(directory, "demo_output"))
    for name in ("before.ot", "after.ot"):
        shutil.copy(os.path.join(directory, name), os.path.join(directory, "demo_output", name))
    shutil.copy(os.path.join(WS, "config", "regions_example.yaml"), os.path.join(directory, "regions.yaml"))
    os.symlink(os.path.join(WS, "config"), os.path.join(directory, "config"))
    os.symlink(os.path.join(WS, "launch"), os.path.join(directory, "launch"))


class Cycles:
    def __init__(self):
        self.lock = threading.Lock()
        self.target_ids = []
        self.sub = rospy.Subscriber("/detector/inconsistencies", InconsistencyArray, self._callback, queue_size=10)

    def _callback(self, msg):
        with self.lock:
            self.target_ids.append(msg.target_id)

    def wait(self, process, timeout_s):
        deadline = time.time() + timeout_s
        while time.time() < deadline and process.poll() is None:
            with self.lock:
                if self.target_ids:
                    return self.target_ids[0]
            time.sleep(0.1)
        return None


class LaunchExamplesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="scd_launch_examples_")
        write_inputs(cls.dir)
        # A short one-rack sweep for the live example (the builder's input).
        subprocess.run(["rosrun", "scenario_sim", "make_scenario", os.path.join(WS, "config", "scenes", "one_rack.yaml"),
                        "--frames", "10", "--duration", "3", "--quiet", "--out", os.path.join(cls.dir, "x.bag")],
                       check=True, timeout=120)
        cls.env = dict(os.environ, HOME=cls.dir)  # demo.launch's journal default is under $HOME

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def launch(self, words, log):
        return subprocess.Popen(["roslaunch"] + words, cwd=self.dir, env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                start_new_session=True)

    @staticmethod
    def stop(process):
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGINT)
            try:
                process.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()

    def run_example(self, command, index):
        words = concrete(command, self.dir)
        topic = arg(words, "target_topic", "/target_octomap")
        live = not arg(words, "target_file")
        log_path = os.path.join(self.dir, "example_%d.log" % index)
        cycles = Cycles()
        with open(log_path, "w") as log:
            processes = [self.launch(words, log)]
            try:
                if live:
                    builders = documented(BUILDER)
                    self.assertTrue(builders, "no build_octree.launch example to feed %s" % command)
                    processes.append(self.launch(concrete(builders[0], self.dir), log))
                got = cycles.wait(processes[0], CYCLE_TIMEOUT_S)
            finally:
                for process in reversed(processes):
                    self.stop(process)
                cycles.sub.unregister()
        with open(log_path) as log:
            tail = log.read()[-3000:]
        self.assertEqual(got, topic, "%s: no detector cycle on %s\n%s" % (command, topic, tail))

    def test_every_documented_example_gets_its_maps(self):
        examples = documented(EXAMPLE)
        self.assertGreaterEqual(len(examples), 5, examples)
        failures = []
        for index, command in enumerate(examples):
            try:
                self.run_example(command, index)
                sys.stderr.write("example ok: %s\n" % command)
            except AssertionError as e:
                failures.append(str(e))
        self.assertFalse(failures, "\n\n".join(failures))


if __name__ == "__main__":
    rospy.init_node("launch_examples_test")
    rostest.rosrun("spatial_change_detection", "launch_examples", LaunchExamplesTest)
