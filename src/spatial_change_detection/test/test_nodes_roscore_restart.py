"""A roscore restarted mid-run: octree_builder_node and detector_node register again and go on.

The test runs its own roscore on a free port, restarts it under the nodes, and then talks to them
only from fresh client processes (which know nothing of the old master), so everything that works
afterwards went through the new master.
"""
import time

import pytest
from scd_common.testing.polling import wait_for
from scd_common.testing.roscore import Roscore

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



@pytest.fixture
def core(tmp_path):
    with Roscore(tmp_path) as core:
        yield core


def test_nodes_register_again_and_go_on_after_a_roscore_restart(core):
    builder = core.start_node("spatial_change_detection", "octree_builder_node", "__name:=builder",
                              "cloud_in:=/cloud", "_publish_rate_hz:=0.0", "_resolution:=0.05")
    detector = core.start_node("spatial_change_detection", "detector_node", "__name:=detector")
    wait_for(lambda: core.knows("/builder") and core.knows("/detector"), 30, "the nodes to come up", period_s=0.2)
    core.run_client(CLIENT)  # the client works against the first master
    time.sleep(6.0)  # a service refresh has run (the nodes remember their services)

    core.stop()
    time.sleep(2.0)
    core.start()
    wait_for(lambda: core.knows("/builder") and core.knows("/detector"), 15,
             "the nodes to register again with the new master", period_s=0.2)
    assert builder.poll() is None and detector.poll() is None
    core.run_client(CLIENT)  # topics both ways, tf, and a service, all through the new master
    _pubs, subs, services = core.master().getSystemState()
    assert ["/detector"] in [s[1] for s in subs if s[0] == "/target_octomap"]
    assert any(name == "/detector/set_parameters" for name, _ in services)  # dynamic_reconfigure
