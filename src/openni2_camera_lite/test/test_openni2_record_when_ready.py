"""record_when_ready waits for the driver's topic, then records like rosbag record.
Runs its own roscore on a free port; every process it starts is stopped by its pid."""
import os
import signal
import socket
import subprocess
import time

import rosbag

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "record_when_ready")
TOPIC = "/camera/depth_registered/image_raw"


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stop(proc):
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def _wait_for(predicate, timeout_s):
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        if predicate():
            return True
        time.sleep(0.1)
    return False


def test_records_only_after_the_topic_appears(tmp_path):
    port = _free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_HOME=str(tmp_path))
    bag = tmp_path / "rec.bag"
    procs = [subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)]
    try:
        assert _wait_for(lambda: subprocess.run(["rostopic", "list"], env=env,
                                                capture_output=True).returncode == 0, 30)
        recorder = subprocess.Popen([SCRIPT, "--wait-for", TOPIC, "--", "-O", str(bag), TOPIC],
                                    env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                    text=True)
        procs.append(recorder)
        time.sleep(2.0)
        assert recorder.poll() is None
        assert not list(tmp_path.glob("rec.bag*")), "recording started before the topic existed"
        procs.append(subprocess.Popen(
            ["rostopic", "pub", "-r", "10", TOPIC, "sensor_msgs/Image",
             "{encoding: 16UC1, width: 1, height: 1, step: 2, data: [1, 2]}"],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        assert _wait_for(lambda: list(tmp_path.glob("rec.bag*")), 30)
        time.sleep(2.0)
    finally:
        for p in reversed(procs):
            _stop(p)
    with rosbag.Bag(str(bag)) as b:
        assert b.get_message_count(TOPIC) >= 3
