#!/usr/bin/env python3
"""Fleet figure: how many robots at 15 Hz QVGA this machine sustains (issue 11).

For N = 1, 2, ... robots, launch/fleet.launch plays N simulated aisle passes at once (15 Hz QVGA,
one bag per robot, make_scenario --robot robot_k, rate 1) into N builders and detectors and one
bridge, with the default builder.yaml / detector.yaml. A robot is kept up with when its builder
integrated >= --min-integrated of the clouds its bag carries (a queue that grows drops clouds:
the builder's cloud subscription holds 5) and its detector's cycle p99 stays within 1/max_rate_hz.
Per robot: CPU of its nodes [% of one core], which is what sizes a deployment.

Usage: fleet_bench.py --work DIR --out bench/results/fleet.md [--max-robots 5]
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "bench", "soak"))

import proc_stats  # noqa: E402

MODEL = os.path.join(ROOT, "config", "world_model_example.json")
AISLE = "-1.0,2.0"  # 10 s at 0.3 m/s: 150 frames at 15 Hz
DETECTOR_RATE_HZ = 2.0  # config/detector.yaml max_rate_hz
START_DELAY_S = 15.0  # the nodes come up and the CPU baseline is taken before the bags play


def run(*cmd):
    r = subprocess.run(list(cmd), capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("fleet_bench: %s failed: %s" % (" ".join(cmd), r.stderr[-2000:]))


def make_data(work, max_robots):
    before, after = os.path.join(work, "before.yaml"), os.path.join(work, "after.yaml")
    if not os.path.exists(os.path.join(work, "before.ot")):
        run("rosrun", "wm_json_bridge", "wm_to_scene", MODEL, "-o", before)
        run("rosrun", "wm_json_bridge", "wm_to_scene", MODEL, "-o", after, "--remove", "box_b3",
            "--add-box", "box_new:BNA20:2.2,-0.32,0.35")
        bag = os.path.join(work, "before.bag")
        run("rosrun", "scenario_sim", "make_scenario", before, "--trajectory", "aisle",
            "--frames", "40", "--seed", "1", "--quiet", "--out", bag)
        run("rosrun", "scd_core", "build_octree", "--bag", bag, "--out",
            os.path.join(work, "before.ot"), "--resolution", "0.05")
    bags = []
    for k in range(1, max_robots + 1):
        bag = os.path.join(work, "robot_%d.bag" % k)
        if not os.path.exists(bag):
            run("rosrun", "scenario_sim", "make_scenario", after, "--trajectory", "aisle",
                "--rack", "rack_r1", "--aisle-range=" + AISLE, "--frames", "0", "--decimate", "2",
                "--seed", str(k), "--robot", "robot_%d" % k, "--quiet", "--out", bag)
        bags.append(bag)
    return bags


def frames_in(bag):
    import rosbag
    with rosbag.Bag(bag) as b:
        return b.get_message_count([t for t in b.get_type_and_topic_info().topics
                                    if t.endswith("depth_registered/image_raw")])


def pass_s(bag):
    """Length of the pass a bag holds [s of bag time; played at rate 1]."""
    import rosbag
    with rosbag.Bag(bag) as b:
        return b.get_end_time() - b.get_start_time()


class Listener:
    def __init__(self, n):
        import rospy
        from diagnostic_msgs.msg import DiagnosticArray
        from std_msgs.msg import Float64
        self.cycles = {"robot_%d" % k: [] for k in range(1, n + 1)}
        self.builder = {}
        for robot, cycles in self.cycles.items():
            rospy.Subscriber("/%s/detector/cycle_time_s" % robot, Float64,
                             lambda m, c=cycles: c.append(m.data))
        rospy.Subscriber("/diagnostics", DiagnosticArray, self._diagnostics)

    def _diagnostics(self, msg):
        for status in msg.status:
            if "octree_builder" in status.name:
                robot = status.name.strip("/").split("/")[0]
                self.builder[robot] = {kv.key: kv.value for kv in status.values}


def one_run(n, bags, work, args):
    """Plays n robots' bags at once; returns per-robot figures."""
    log = os.path.join(work, "fleet_%d.log" % n)
    launch = subprocess.Popen(
        ["roslaunch", os.path.join(ROOT, "launch", "fleet.launch"), "robots:=%d" % n,
         "model_file:=" + os.path.join(work, "before.ot"), "bags:=" + " ".join(bags[:n]),
         "start_delay_s:=%g" % START_DELAY_S, "journal:=" + os.path.join(work, "j%d.jsonl" % n)],
        stdout=open(log, "w"), stderr=subprocess.STDOUT, start_new_session=True)
    started = time.monotonic()
    try:
        listener = Listener(n)
        deadline = time.monotonic() + 60
        pids = {}
        while time.monotonic() < deadline:
            pids = proc_stats.node_pids("/fleet_bench")
            if sum(p.startswith("/robot_") for p in pids) >= 4 * n and {
                    "/fleet_player", "/wm_json_bridge", "/model_publisher"} <= set(pids):
                break
            time.sleep(0.5)
        else:
            raise RuntimeError("fleet of %d not up in 60 s: see %s" % (n, log))
        cpu0 = {name: (time.monotonic(), proc_stats.cpu_s(pid)) for name, pid in pids.items()}
        if time.monotonic() - started > START_DELAY_S - 3.0:
            raise RuntimeError("fleet of %d came up late: the bags may have started before "
                               "the CPU baseline; see %s" % (n, log))
        last = dict(cpu0)
        player_gone = None
        # After the bags end, 3 s for the clouds still queued (a builder that lags shows here).
        while player_gone is None or time.monotonic() - player_gone < 3.0:
            if launch.poll() is not None:
                raise RuntimeError("fleet.launch of %d ended early: see %s" % (n, log))
            for name, pid in pids.items():
                c = proc_stats.cpu_s(pid)
                if c is not None:
                    last[name] = (time.monotonic(), c)
            if player_gone is None and proc_stats.cpu_s(pids["/fleet_player"]) is None:
                player_gone = time.monotonic()
            time.sleep(0.5)
        time.sleep(1.5)  # the builders' next 1 Hz /diagnostics
        # Per second of the pass: the nodes idle before and after it (timers only).
        cpu = {name: 100.0 * (last[name][1] - cpu0[name][1]) / pass_s(bags[0])
               for name in pids if cpu0[name][1] is not None}
    finally:
        if launch.poll() is None:
            os.killpg(launch.pid, signal.SIGINT)
            launch.wait(30)
    rows = []
    for k in range(1, n + 1):
        robot = "robot_%d" % k
        b = listener.builder.get(robot, {})
        cycles = listener.cycles[robot]
        rows.append({
            "robot": robot,
            "frames": frames_in(bags[k - 1]),
            "integrated": int(b.get("integrated", 0)),
            "dropped": int(b.get("dropped", 0)),
            "refused": int(b.get("refused", 0)),
            "cycles": len(cycles),
            "cycle_p50_s": proc_stats.percentile(cycles, 50),
            "cycle_p99_s": proc_stats.percentile(cycles, 99),
            "cpu_pct": sum(v for name, v in cpu.items() if name.startswith("/%s/" % robot)),
        })
    shared = {name: v for name, v in cpu.items() if not name.startswith("/robot_")}
    return rows, shared


def kept_up(row, args):
    return (row["integrated"] >= args.min_integrated * row["frames"]
            and row["cycle_p99_s"] is not None and row["cycle_p99_s"] <= 1.0 / DETECTOR_RATE_HZ)


def report(results, args):
    lines = ["# Fleet: robots at 15 Hz QVGA on this machine", "",
             "`bench/run_fleet.sh` (issue 11): `launch/fleet.launch robots:=N` with N simulated "
             "aisle passes played at once (rate 1, 15 Hz QVGA, 150 frames each, `make_scenario "
             "--robot robot_k`), default `config/builder.yaml` / `config/detector.yaml` (5 cm, "
             "builder publishes at 1 Hz, detector at most %g Hz, 2 threads each), one bridge. A "
             "robot is kept up with when its builder integrated >= %d %% of its clouds (a growing "
             "queue drops clouds) and its detector cycle p99 <= %g s. %d cores (`nproc`), shared "
             "with whatever else ran." % (DETECTOR_RATE_HZ, 100 * args.min_integrated,
                                          1 / DETECTOR_RATE_HZ, os.cpu_count()), ""]
    best = 0
    for n, (rows, _) in sorted(results.items()):
        if all(kept_up(r, args) for r in rows):
            best = max(best, n)
    tried = max(results)
    if best == tried == args.max_robots:
        lines += ["**Sustained: at least %d robots**, the most tried (`fleet.launch` takes up to 5); "
                  "every robot kept up at every N." % best, ""]
    else:
        lines += ["**Sustained: %d robot(s)** (the largest N at which every robot kept up)." % best,
                  ""]
    lines += ["| N | robot | clouds in bag | integrated | dropped (tf) | refused | detector cycles "
              "| cycle p50 / p99 [ms] | CPU of its nodes [% of a core] | kept up |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for n, (rows, shared) in sorted(results.items()):
        for r in rows:
            p50 = "%.0f" % (1000 * r["cycle_p50_s"]) if r["cycle_p50_s"] is not None else "-"
            p99 = "%.0f" % (1000 * r["cycle_p99_s"]) if r["cycle_p99_s"] is not None else "-"
            lines.append("| %d | %s | %d | %d | %d | %d | %d | %s / %s | %.0f | %s |" % (
                n, r["robot"], r["frames"], r["integrated"], r["dropped"], r["refused"],
                r["cycles"], p50, p99, r["cpu_pct"], "yes" if kept_up(r, args) else "**no**"))
    lines += ["", "Shared nodes [% of a core] per N: " + "; ".join(
        "N=%d: %s" % (n, ", ".join("%s %.0f" % (k, v) for k, v in sorted(shared.items())))
        for n, (_, shared) in sorted(results.items())), ""]
    one = results.get(1)
    if one:
        lines += ["Per robot (N = 1): %.0f %% of a core for its cloud nodelet, builder and detector: "
                  "the figure to size a deployment with (cores needed ~ robots x that / 100, plus the "
                  "bridge)." % one[0][0]["cpu_pct"], ""]
    with open(args.out, "w") as f:
        f.write("\n".join(lines))
    with open(os.path.splitext(args.out)[0] + ".json", "w") as f:
        json.dump({str(n): rows for n, (rows, _) in results.items()}, f, indent=1)
    print("\n".join(lines))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--work", required=True, help="bags, model and logs (kept: reused next time)")
    p.add_argument("--out", required=True, help="report (.md; a .json beside it)")
    p.add_argument("--max-robots", type=int, default=5)
    p.add_argument("--min-integrated", type=float, default=0.95)
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    bags = make_data(args.work, args.max_robots)
    port = proc_stats.free_port()
    os.environ["ROS_MASTER_URI"] = "http://localhost:%d" % port
    core = subprocess.Popen(["roscore", "-p", str(port)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        time.sleep(3)
        import rospy
        rospy.init_node("fleet_bench", disable_signals=True)
        results = {}
        for n in range(1, args.max_robots + 1):
            rows, shared = one_run(n, bags, args.work, args)
            results[n] = (rows, shared)
            print("fleet_bench: N=%d: %s" % (n, ", ".join(
                "%s %d/%d clouds, p99 %s, %.0f %%" % (r["robot"], r["integrated"], r["frames"],
                r["cycle_p99_s"], r["cpu_pct"]) for r in rows)), flush=True)
            if not all(kept_up(r, args) for r in rows):
                break  # more robots only fall further behind
        report(results, args)
    finally:
        os.killpg(core.pid, signal.SIGINT)
        core.wait(30)


if __name__ == "__main__":
    main()
