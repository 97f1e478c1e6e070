#!/usr/bin/env python3
"""rostest: launch/fleet.launch with 3 simulated robots on overlapping parts of the aisle.

The World Model example with box_b3 removed (rack_r1, x = 0) and box_new added (rack_r2, x = 2.2).
robot_1 drives x -1.0..0.8 (sees box_b3 only), robot_2 1.5..3.0 (box_new only), robot_3
-0.5..2.7 (both); a ray cast (bench/live/first_view.py) checks that premise. robot_2's nodes are
killed once its box_new update is in the journal, mid-pass. The journal must hold each real change
exactly once, naming every robot that saw it, and neither ends (the killed robot's change is not
lost; robot_3 joins it). A person walks through the aisle in robot_3's pass (bench/live/
add_walker.py, 1.2 m/s against the robot, in its view for about 10 frames): nothing in the journal
may come from the space it swept. QVGA, 10 Hz frames, bags at half rate, 2 cm: about a minute.
"""

import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import rosgraph
import rospkg
import rostest

from wm_json_bridge.journal import read_journal

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
MODEL = os.path.join(ROOT, "config", "world_model_example.json")
PASSES = {"robot_1": "-1.0,0.8", "robot_2": "1.5,3.0", "robot_3": "-0.5,2.7"}
SEEN_BY = {"box_b3": {"robot_1", "robot_3"}, "box_new": {"robot_2", "robot_3"}}
BOX_NEW_CENTER = (2.2, -0.32, 0.45)
KILLED = "robot_2"
WALKER_ROBOT = "robot_3"
WALKER_START_S = 2.75  # it crosses robot_3's view mid-pass
WALKER_MARGIN_M = 0.1  # as bench/live/report.py


def sim_args(scene, robot):
    return [scene, "--trajectory", "aisle", "--rack", "rack_r1", "--aisle-range=" + PASSES[robot],
            "--frames", "0", "--decimate", "3", "--seed", str(10 + int(robot[-1]))]


def run(*cmd):
    r = subprocess.run(list(cmd), capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        raise AssertionError("%s failed (%d): %s" % (" ".join(cmd), r.returncode, r.stderr[-2000:]))


class FleetTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="scd_fleet_")
        self.launch = None

    def tearDown(self):
        if self.launch is not None and self.launch.poll() is None:
            self.launch.send_signal(subprocess.signal.SIGINT)
            try:
                self.launch.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.launch.kill()
        shutil.rmtree(self.dir, ignore_errors=True)

    def path(self, name):
        return os.path.join(self.dir, name)

    def make_data(self):
        before, after = self.path("before.yaml"), self.path("after.yaml")
        run("rosrun", "wm_json_bridge", "wm_to_scene", MODEL, "-o", before)
        run("rosrun", "wm_json_bridge", "wm_to_scene", MODEL, "-o", after, "--remove", "box_b3",
            "--add-box", "box_new:BNA20:2.2,-0.32,0.35")
        run("rosrun", "scenario_sim", "make_scenario", before, "--trajectory", "aisle",
            "--frames", "40", "--seed", "1", "--quiet", "--out", self.path("before.bag"))
        run("rosrun", "scd_core", "build_octree", "--bag", self.path("before.bag"),
            "--out", self.path("before.ot"), "--resolution", "0.02")
        walker = self.path("walker.yaml")
        r = subprocess.run([os.path.join(ROOT, "bench", "live", "add_walker.py"), after, walker,
                            "--start-s", str(WALKER_START_S)],
                           capture_output=True, text=True, timeout=60, check=True)
        self.walker_bounds = [float(v) for v in r.stdout.split(",")]
        self.scenes = {robot: walker if robot == WALKER_ROBOT else after for robot in PASSES}
        for robot in PASSES:
            run("rosrun", "scenario_sim", "make_scenario", *sim_args(self.scenes[robot], robot),
                "--robot", robot, "--quiet", "--out", self.path(robot + ".bag"))
        for name, conf in (("builder", "publish_rate_hz: 2.0"), ("detector", "max_rate_hz: 2.0")):
            with open(os.path.join(ROOT, "config", name + ".yaml")) as f:
                text = f.read()
            # Three robots' nodes share two cores: one thread each.
            with open(self.path(name + ".yaml"), "w") as f:
                f.write(text + "\n%s\nnum_threads: 1\n" % conf)

    def check_premise(self):
        """Which robot's camera sees which change (ray cast, >= 50 pixels in >= 20 frames)."""
        sys.path.insert(0, os.path.join(ROOT, "bench", "live"))
        from first_view import pixels_on
        from scenario_sim.cli import build_parser, config_from_args
        from scenario_sim.scenario import Scenario
        from scenario_sim.scene import load_scene

        for obj, scene in (("box_b3", "before.yaml"), ("box_new", "after.yaml")):
            for robot in PASSES:
                args = build_parser().parse_args(sim_args(self.path(scene), robot) + ["--out", "x"])
                sc = Scenario(load_scene(args.scene), config_from_args(args))
                px = [c[obj] for _, c in pixels_on(sc, [obj])]
                if robot in SEEN_BY[obj]:
                    self.assertGreaterEqual(sum(p >= 50 for p in px), 20, (obj, robot))
                else:
                    self.assertEqual(max(px), 0, (obj, robot))
        self.assertGreaterEqual(self.walker_frames(), 5)

    def walker_frames(self):
        """Frames of WALKER_ROBOT's pass with >= 50 pixels on the person, where it is then."""
        from first_view import cast_rays
        from scenario_sim.cli import build_parser, config_from_args
        from scenario_sim.scenario import Scenario
        from scenario_sim.scene import load_scene

        scene = self.scenes[WALKER_ROBOT]
        args = build_parser().parse_args(sim_args(scene, WALKER_ROBOT) + ["--out", "x"])
        sc = Scenario(load_scene(args.scene), config_from_args(args))
        cam, seen = sc.camera, 0
        for k in sc.frame_indices:
            sample = sc.samples[k]
            prims = sc.scene.primitives_at(sample.t_s)
            pose = sc.nominal_world_from_optical(sample) @ sc.calibration_offset
            hits = cast_rays(prims, pose, sc._rays, cam)
            valid = ((hits.index >= 0) & (hits.depth_m >= cam.min_range_m)
                     & (hits.depth_m <= cam.max_range_m))
            person = [i for i, p in enumerate(prims) if p.object_id == "person_walker"]
            seen += sum(int(((hits.index == i) & valid).sum()) for i in person) >= 50
        return seen

    def journal(self):
        return read_journal(self.path("journal.jsonl")).records

    def wait_for(self, what, cond, timeout_s):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if self.launch.poll() is not None:
                self.fail("fleet.launch ended (%d) while waiting for %s"
                          % (self.launch.returncode, what))
            if cond():
                return
            time.sleep(0.5)
        self.fail("timed out waiting for %s; journal: %s"
                  % (what, [r["text"] for r in self.journal()]))

    def test_three_robots_one_journal_each_change_once_with_its_sources(self):
        self.make_data()
        self.check_premise()
        bags = " ".join(self.path(r + ".bag") for r in PASSES)
        self.launch = subprocess.Popen(
            ["roslaunch", os.path.join(ROOT, "launch", "fleet.launch"), "robots:=3",
             "model_file:=" + self.path("before.ot"), "bags:=" + bags, "rate:=0.5",
             "resolution:=0.02", "journal:=" + self.path("journal.jsonl"),
             "builder_config:=" + self.path("builder.yaml"),
             "detector_config:=" + self.path("detector.yaml")],
            stdout=open(self.path("fleet.log"), "w"), stderr=subprocess.STDOUT)
        master = rosgraph.Master("/fleet_test")

        def box_new_docs():
            return [r for r in self.journal() if r["kind"] == "exceeding"
                    and all(abs(a - b) < 0.25 for a, b in zip(r["center"], BOX_NEW_CENTER))]

        self.wait_for("robot_2's box_new update",
                      lambda: any(r["source"]["robot"] == KILLED for r in box_new_docs()), 120)
        victims = [n for n in rosnode_list(master) if n.startswith("/%s/" % KILLED)]
        self.assertEqual(len(victims), 4, victims)  # nodelet manager + cloud, builder, detector
        subprocess.run(["rosnode", "kill"] + victims, check=True, stdout=subprocess.DEVNULL,
                       timeout=30)
        killed_at = len(self.journal())
        self.wait_for("robot_3 on box_new", lambda: any(
            "robot_3" in r["sources"] for r in box_new_docs()), 120)
        self.wait_for("the end of the bags",
                      lambda: "/fleet_player" not in rosnode_list(master), 120)
        time.sleep(3.0)  # the last cycles in flight reach the journal

        recs = self.journal()  # read_journal raises on a gap in seq
        self.assertEqual([r["seq"] for r in recs], list(range(1, len(recs) + 1)))
        for obj, robots in SEEN_BY.items():
            if obj == "box_b3":
                docs = [r for r in recs if r["attribution"].get("object_id") == "box_b3"
                        and r["kind"] == "missing"]
            else:
                docs = box_new_docs()
            detected = [r for r in docs if r["event"] == "detected"]
            self.assertEqual(len(detected), 1, [r["text"] for r in docs])
            track = [r for r in recs if r["track_id"] == detected[0]["track_id"]]
            self.assertEqual(set(track[-1]["sources"]), robots, track[-1])
            self.assertEqual([r["event"] for r in track if r["event"] not in ("detected", "seen")],
                             [], obj)
        self.assertFalse([r for r in recs[killed_at:] if r["source"]["robot"] == KILLED])
        b, m = self.walker_bounds, WALKER_MARGIN_M
        walker_docs = [r["text"] for r in recs if r["event"] == "detected" and all(
            b[i] - m <= r["center"][i] <= b[3 + i] + m for i in range(3))]
        self.assertEqual(walker_docs, [], "updates from the walking person")
        print("fleet journal: %d documents, %d detected (2 real changes)" % (
            len(recs), sum(r["event"] == "detected" for r in recs)))
        for r in recs:
            print("#%d %s %s %s" % (r["seq"], r["event"], ",".join(r["sources"]), r["text"]))


def rosnode_list(master):
    pubs, subs, srvs = master.getSystemState()
    return {n for _, nodes in pubs + subs + srvs for n in nodes}


if __name__ == "__main__":
    rospkg.RosPack()  # fails early without a sourced workspace
    rostest.rosrun("wm_json_bridge", "fleet", FleetTest)
