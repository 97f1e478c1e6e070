"""A roscore restarted mid-run: octree_builder_node and detector_node register again and go on.

The test runs its own roscore on a free port, restarts it under the nodes, and then talks to them
only from fresh client processes (which know nothing of the old master), so everything that works
afterwards went through the new master.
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
import sys, time
import rospy, tf2_ros
from geometry_msgs.msg import TransformStamped
from octomap_compat_msgs.msg import Octomap
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Header
from std_srvs.srv import Empty
rospy.init_node("restart_client", anonymous=True)
maps = []
rospy.Subscriber("/octomap_binary", Octomap, maps.append)
pub = rospy.Publisher("/cloud", PointCloud2, queue_size=5)
tf = TransformStamped()
tf.header.stamp = rospy.Time.now()
tf.header.frame_id, tf.child_frame_id = "world", "cam"
tf.transform.translation.z, tf.transform.rotation.w = 1.0, 1.0
static = tf2_ros.StaticTransformBroadcaster()
static.sendTransform(tf)
deadline = time.time() + 20
while pub.get_num_connections() == 0 and time.time() < deadline:
    time.sleep(0.1)
stamp = rospy.Time.now()
cloud = point_cloud2.create_cloud_xyz32(Header(frame_id="cam", stamp=stamp), [(2.0, 0.0, 0.0), (2.0, 0.2, 0.0)])
while time.time() < deadline and not any(m.header.stamp == stamp for m in maps):
    pub.publish(cloud)
    time.sleep(0.3)
if not any(m.header.stamp == stamp for m in maps):
    sys.exit("no map with the cloud's stamp from the builder")
rospy.wait_for_service("/builder/reset", 5)
rospy.ServiceProxy("/builder/reset", Empty)()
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


class Roscore:
    def __init__(self, env, port):
        self.env, self.port, self.proc = env, port, None
        self.uri = "http://localhost:%d/" % port

    def start(self):
        self.proc = subprocess.Popen(["roscore", "-p", str(self.port)], env=self.env, start_new_session=True,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wait_until(lambda: rosgraph.Master("/t", master_uri=self.uri).is_online(), 30, "roscore is up")

    def stop(self):
        os.killpg(self.proc.pid, signal.SIGINT)
        self.proc.wait(20)
        wait_until(lambda: not rosgraph.Master("/t", master_uri=self.uri).is_online(), 10, "roscore is down")

    def knows(self, node):
        try:
            rosgraph.Master("/t", master_uri=self.uri).lookupNode(node)
            return True
        except (rosgraph.masterapi.Error, OSError):
            return False


@pytest.fixture
def ros(tmp_path):
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d/" % free_port(), ROS_LOG_DIR=str(tmp_path))
    core = Roscore(env, int(env["ROS_MASTER_URI"].rsplit(":", 1)[1].strip("/")))
    core.start()
    nodes = []
    yield core, nodes
    for proc in nodes:
        proc.send_signal(signal.SIGINT)
        proc.wait(20)
    core.stop()


def start_node(core, nodes, exe_name, *args):
    exe = roslib.packages.find_node("spatial_change_detection", exe_name)[0]
    proc = subprocess.Popen([exe] + list(args), env=core.env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    nodes.append(proc)
    return proc


def run_client(core):
    result = subprocess.run([sys.executable, "-c", CLIENT], env=core.env, capture_output=True, text=True, timeout=60)
    assert result.returncode == 0 and "OK" in result.stdout, result.stderr[-2000:]


def test_nodes_register_again_and_go_on_after_a_roscore_restart(ros):
    core, nodes = ros
    builder = start_node(core, nodes, "octree_builder_node", "__name:=builder", "cloud_in:=/cloud",
                         "_publish_rate_hz:=0.0", "_resolution:=0.05")
    detector = start_node(core, nodes, "detector_node", "__name:=detector")
    wait_until(lambda: core.knows("/builder") and core.knows("/detector"), 30, "the nodes are up")
    run_client(core)  # the client works against the first master
    time.sleep(6.0)  # a service refresh has run (the nodes remember their services)

    core.stop()
    time.sleep(2.0)
    core.start()
    wait_until(lambda: core.knows("/builder") and core.knows("/detector"), 15,
               "the nodes registered again with the new master")
    assert builder.poll() is None and detector.poll() is None
    run_client(core)  # topics both ways, tf, and a service, all through the new master
    _pubs, subs, services = rosgraph.Master("/t", master_uri=core.uri).getSystemState()
    assert ["/detector"] in [s[1] for s in subs if s[0] == "/target_octomap"]
    assert any(name == "/detector/set_parameters" for name, _ in services)  # dynamic_reconfigure
