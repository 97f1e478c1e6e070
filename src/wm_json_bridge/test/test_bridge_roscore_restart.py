"""A roscore restarted mid-run: the bridge node registers again and goes on.

The test runs its own roscore on a free port, restarts it under the node, and then talks to the
node only from a fresh client process, so what works afterwards went through the new master.
"""
import os
import signal
import socket
import subprocess
import sys
import time

import pytest
import roslib.packages
import rosgraph

CLIENT = r"""
import json, sys, time
import rospy
from geometry_msgs.msg import Point
from scd_msgs.msg import Inconsistency, InconsistencyArray
from std_msgs.msg import String
region = sys.argv[1]
rospy.init_node("restart_client", anonymous=True)
docs = []
rospy.Subscriber("/world_model_updates", String, lambda m: docs.append(json.loads(m.data)))
pub = rospy.Publisher("/inconsistencies", InconsistencyArray, queue_size=5)
msg = InconsistencyArray(mode=InconsistencyArray.MODE_REGIONS, model_id="/regions", target_id="t", algorithm="fast")
msg.header.frame_id = "world"
msg.inconsistencies = [Inconsistency(kind=Inconsistency.EXCEEDING, center=Point(1, 1, 0.5), volume=0.002,
                                     min=Point(0.95, 0.95, 0.45), max=Point(1.05, 1.05, 0.55), cell_count=16,
                                     region_id=region, region_name=region)]
deadline = time.time() + 20
while time.time() < deadline and not any(d.get("region", {}).get("id") == region for d in docs):
    msg.header.stamp = rospy.Time.now()
    pub.publish(msg)
    time.sleep(0.3)
if not any(d.get("region", {}).get("id") == region for d in docs):
    sys.exit("no update document for region %s" % region)
print("OK")
"""


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def wait_until(cond, timeout_s, what):
    deadline = time.time() + timeout_s
    while not cond():
        assert time.time() < deadline, "timed out waiting until " + what
        time.sleep(0.2)


def online(uri):
    return rosgraph.Master("/t", master_uri=uri).is_online()


def knows(uri, node):
    try:
        rosgraph.Master("/t", master_uri=uri).lookupNode(node)
        return True
    except (rosgraph.masterapi.Error, OSError):
        return False


@pytest.fixture
def master(tmp_path):
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d/" % port, ROS_LOG_DIR=str(tmp_path))
    procs = {}

    def start():
        procs["core"] = subprocess.Popen(["roscore", "-p", str(port)], env=env, start_new_session=True,
                                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wait_until(lambda: online(env["ROS_MASTER_URI"]), 30, "roscore is up")

    def stop():
        os.killpg(procs["core"].pid, signal.SIGINT)
        procs["core"].wait(20)
        wait_until(lambda: not online(env["ROS_MASTER_URI"]), 10, "roscore is down")

    start()
    yield env, start, stop, procs
    if "bridge" in procs:
        procs["bridge"].send_signal(signal.SIGINT)
        procs["bridge"].wait(20)
    stop()


def run_client(env, region):
    result = subprocess.run([sys.executable, "-c", CLIENT, region], env=env, capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 0 and "OK" in result.stdout, result.stderr[-2000:]


def test_the_bridge_registers_again_and_goes_on_after_a_roscore_restart(master, tmp_path):
    env, start, stop, procs = master
    uri = env["ROS_MASTER_URI"]
    exe = roslib.packages.find_node("wm_json_bridge", "wm_json_bridge_node")[0]
    procs["bridge"] = subprocess.Popen([exe, "__name:=bridge", "_journal_path:=" + str(tmp_path / "j.jsonl")],
                                       env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wait_until(lambda: knows(uri, "/bridge"), 30, "the bridge is up")
    run_client(env, "before")

    stop()
    time.sleep(2.0)
    start()
    wait_until(lambda: knows(uri, "/bridge"), 15, "the bridge registered again with the new master")
    assert procs["bridge"].poll() is None
    run_client(env, "after")  # subscription and publication, through the new master
