#!/usr/bin/env python3
"""Soak run (issue 12): the live chain on a looping aisle recording for a fixed time, sampled.

rosbag play --loop -> depth_image_proc -> octree_builder -> detector (model octree from a file,
target live) -> wm_json_bridge, started from the user's launch files (bench/soak/soak.launch).
Every --sample-s it records each node's RSS and CPU, the builder's integrated / dropped /
refused clouds (its /diagnostics), and the detector's cycle times (~cycle_time_s). At the end it
checks that no node died and that the journal parses with gap-free sequence numbers, and writes
<out>.md, <out>.json and <out>.png (RSS over time).

    source devel/setup.bash
    bench/soak/soak.py --duration-s 600 --resolution qvga --rate-hz 30 --out bench/results/soak_qvga_30hz
Exit status: 0 targets held, 1 a target missed (the report says which), 2 the run failed.
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)

import proc_stats  # noqa: E402
import soak_report  # noqa: E402

NODES = ("/player", "/camera/camera_nodelet_manager", "/octree_builder", "/detector",
         "/wm_json_bridge")
#: RSS may grow this much per node after the warm-up (issue 12's target) [MiB/min]
MAX_GROWTH_MIB_PER_MIN = 1.0
WORLD_MODEL = os.path.join(ROOT, "config", "world_model_example.json")
# The demo's drift: one modelled box taken away, one unmodelled box put on a rack.
AFTER_EDITS = ("--remove", "box_b3", "--add-box", "box_new:BNA20:2.2,-0.32,0.35")


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration-s", type=float, default=600.0, help="how long the chain runs [s]")
    p.add_argument("--sample-s", type=float, default=10.0, help="sampling period [s]")
    p.add_argument("--warmup-s", type=float, default=60.0,
                   help="RSS growth is fitted after this [s] (the map fills during the first pass)")
    p.add_argument("--resolution", choices=("qvga", "vga"), default="qvga")
    p.add_argument("--rate-hz", type=float, default=30.0, help="camera frame rate of the recording")
    p.add_argument("--pass-s", type=float, default=20.0, help="length of one aisle pass [s]")
    p.add_argument("--cache", default=os.path.join(ROOT, "bench", "cache"),
                   help="where the recordings are kept between runs")
    p.add_argument("--out", required=True, help="output path without extension")
    return p.parse_args(argv)


def run(cmd, **kw):
    print("+ " + " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, **kw)


def recordings(args):
    """(looped bag, model octree) paths, made once per resolution and rate."""
    os.makedirs(args.cache, exist_ok=True)
    tag = f"soak_{args.resolution}_{args.rate_hz:g}hz_{args.pass_s:g}s"
    bag, model = (os.path.join(args.cache, f"{tag}{ext}") for ext in (".bag", "_model.ot"))
    if os.path.exists(bag) and os.path.exists(model):
        return bag, model
    work = tempfile.mkdtemp(prefix="soak_scenes_")
    before, after = os.path.join(work, "before.yaml"), os.path.join(work, "after.yaml")
    run(["rosrun", "wm_json_bridge", "wm_to_scene", WORLD_MODEL, "-o", before])
    run(["rosrun", "wm_json_bridge", "wm_to_scene", WORLD_MODEL, "-o", after, *AFTER_EDITS])
    decimate = max(1, round(30.0 / args.rate_hz))   # the simulator samples its trajectory at 30 Hz
    run(["rosrun", "scenario_sim", "make_scenario", after, "--trajectory", "aisle", "--frames", "0",
         "--decimate", str(decimate), "--duration", str(args.pass_s), "--resolution",
         args.resolution, "--seed", "2", "--quiet", "--out", bag + ".tmp.bag"])
    model_bag = os.path.join(work, "before.bag")
    run(["rosrun", "scenario_sim", "make_scenario", before, "--trajectory", "aisle", "--frames", "40",
         "--resolution", "qvga", "--seed", "1", "--quiet", "--out", model_bag])
    run(["rosrun", "scd_core", "build_octree", "--bag", model_bag, "--out", model, "--resolution", "0.02"])
    os.replace(bag + ".tmp.bag", bag)
    shutil.rmtree(work, ignore_errors=True)
    return bag, model


class Listener:
    """The detector's cycle times and the builder's counters, as they arrive."""

    def __init__(self):
        import rospy
        from diagnostic_msgs.msg import DiagnosticArray
        from std_msgs.msg import Float64
        self.cycles_s, self.builder = [], {}
        rospy.Subscriber("/detector/cycle_time_s", Float64, lambda m: self.cycles_s.append(m.data))
        rospy.Subscriber("/diagnostics", DiagnosticArray, self._diagnostics)

    def _diagnostics(self, msg):
        for status in msg.status:
            if "octree_builder" in status.name:
                self.builder = {kv.key: kv.value for kv in status.values}

    def take_cycles(self):
        out, self.cycles_s = self.cycles_s, []
        return out


def counter(values, key):
    try:
        return int(values[key])
    except (KeyError, ValueError):
        return None


def soak(args, bag, model, journal, env, log):
    """Runs the chain and samples it: (samples, crashed node names)."""
    import rospy
    launch = subprocess.Popen(
        ["roslaunch", "-p", env["ROS_PORT"], os.path.join(HERE, "soak.launch"), f"bag:={bag}",
         f"model_file:={model}", f"journal:={journal}"],
        stdout=open(log, "w"), stderr=subprocess.STDOUT, env=env, start_new_session=True)
    try:
        rospy.init_node("soak", anonymous=False, disable_signals=True)
        listener = Listener()
        deadline = time.monotonic() + 60.0
        pids = {}
        while time.monotonic() < deadline and len(pids) < len(NODES):
            if launch.poll() is not None:
                raise RuntimeError(f"roslaunch exited ({launch.returncode}); see {log}")
            pids = proc_stats.node_pids("/soak", NODES)
            time.sleep(1.0)
        if len(pids) < len(NODES):
            raise RuntimeError(f"nodes not up after 60 s: {sorted(set(NODES) - set(pids))}; see {log}")
        print(f"soak: chain up ({len(pids)} nodes), running {args.duration_s:g} s", flush=True)
        start = time.monotonic()
        last_cpu = {n: (start, proc_stats.cpu_s(p)) for n, p in pids.items()}
        samples, crashed = [], set()
        while time.monotonic() - start < args.duration_s:
            time.sleep(max(0.0, args.sample_s - (time.monotonic() - start) % args.sample_s))
            now = time.monotonic()
            row = {"t_s": round(now - start, 1), "nodes": {}}
            for name, pid in pids.items():
                rss, cpu = proc_stats.rss_mib(pid), proc_stats.cpu_s(pid)
                if rss is None:
                    crashed.add(name)
                    continue
                t0, c0 = last_cpu[name]
                row["nodes"][name] = {"rss_mib": round(rss, 2),
                                      "cpu_pct": round(100.0 * (cpu - c0) / (now - t0), 1)}
                last_cpu[name] = (now, cpu)
            cycles = listener.take_cycles()
            row["cycles"] = len(cycles)
            row["cycle_p50_s"] = proc_stats.percentile(cycles, 50)
            row["cycle_p99_s"] = proc_stats.percentile(cycles, 99)
            for key in ("integrated", "dropped", "refused"):
                row[key] = counter(listener.builder, key)
            samples.append(row)
            print(soak_report.progress_line(row, args.duration_s), flush=True)
            if launch.poll() is not None:
                crashed.add("roslaunch")
                break
        return samples, sorted(crashed)
    finally:
        if launch.poll() is None:
            os.killpg(launch.pid, signal.SIGINT)
            try:
                launch.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(launch.pid, signal.SIGKILL)
        import rospy
        rospy.signal_shutdown("soak done")


def main(argv=None):
    args = parse_args(argv)
    if "ROS_DISTRO" not in os.environ and not shutil.which("roslaunch"):
        print("soak: source devel/setup.bash first", file=sys.stderr)
        return 2
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    bag, model = recordings(args)
    port = str(proc_stats.free_port())
    work = tempfile.mkdtemp(prefix="soak_run_")
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}", ROS_PORT=port,
               ROS_LOG_DIR=os.path.join(work, "log"))
    os.environ.update(ROS_MASTER_URI=env["ROS_MASTER_URI"], ROS_LOG_DIR=env["ROS_LOG_DIR"])
    journal, log = os.path.join(work, "journal.jsonl"), os.path.join(work, "launch.log")
    core = subprocess.Popen(["roscore", "-p", port], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, env=env, start_new_session=True)
    try:
        time.sleep(3.0)
        samples, crashed = soak(args, bag, model, journal, env, log)
    except RuntimeError as e:
        print(f"soak: {e}", file=sys.stderr)
        return 2
    finally:
        os.killpg(core.pid, signal.SIGINT)
        core.wait(30)
    result = soak_report.evaluate(args, samples, crashed, journal, MAX_GROWTH_MIB_PER_MIN)
    soak_report.write(args.out, args, result, samples)
    print(f"soak: {'targets held' if result['ok'] else 'TARGET MISSED'}; report {args.out}.md; "
          f"launch log {log}")
    return 0 if result["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
