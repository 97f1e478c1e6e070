"""A roscore restarted mid-run: the bridge node registers again and goes on.

The test runs its own roscore on a free port, restarts it under the node, and then talks to the
node only from a fresh client process, so what works afterwards went through the new master.
"""
import time

import pytest
from scd_common.testing.polling import wait_for
from scd_common.testing.roscore import Roscore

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



@pytest.fixture
def core(tmp_path):
    with Roscore(tmp_path) as core:
        yield core


def test_the_bridge_registers_again_and_goes_on_after_a_roscore_restart(core, tmp_path):
    bridge = core.start_node("wm_json_bridge", "wm_json_bridge_node", "__name:=bridge",
                             "_journal_path:=" + str(tmp_path / "j.jsonl"))
    wait_for(lambda: core.knows("/bridge"), 30, "the bridge to come up", period_s=0.2)
    core.run_client(CLIENT, "before")

    core.stop()
    time.sleep(2.0)
    core.start()
    wait_for(lambda: core.knows("/bridge"), 15, "the bridge to register again with the new master", period_s=0.2)
    assert bridge.poll() is None
    core.run_client(CLIENT, "after")  # subscription and publication, through the new master
