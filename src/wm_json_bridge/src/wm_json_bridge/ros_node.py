"""rospy glue of the bridge: params -> BridgeConfig, InconsistencyArray -> Cycle, docs -> String.

With master_reconnect.py, the only modules of the package that import rospy or messages.
"""

import functools
import json
import threading

import rospy
from scd_common.node_help import exit_if_help
from scd_msgs.msg import Inconsistency, InconsistencyArray
from std_msgs.msg import String

from .bridge import Bridge
from .config import BridgeConfig
from .detections import EXCEEDING, MISSING, Cycle, Detection
from .master_reconnect import MasterReconnect

_KINDS = {Inconsistency.EXCEEDING: EXCEEDING, Inconsistency.MISSING: MISSING}
_MODES = {InconsistencyArray.MODE_OCTREE: "octree", InconsistencyArray.MODE_REGIONS: "regions"}


def config_from_params():
    """The one place rosparams are read: every BridgeConfig field from ``~<field>``."""
    values = {k: rospy.get_param("~" + k) for k in BridgeConfig.keys() if rospy.has_param("~" + k)}
    return BridgeConfig.from_dict(values)


def cycle_from_msg(msg, source_node, robot_id=""):
    dets = [
        Detection(
            kind=_KINDS.get(i.kind, "kind_%d" % i.kind),
            center=(i.center.x, i.center.y, i.center.z),
            volume_m3=i.volume,
            min=(i.min.x, i.min.y, i.min.z),
            max=(i.max.x, i.max.y, i.max.z),
            cell_count=i.cell_count,
            region_id=i.region_id,
            region_name=i.region_name,
        )
        for i in msg.inconsistencies
    ]
    return Cycle(
        stamp_s=msg.header.stamp.to_sec(),
        frame_id=msg.header.frame_id,
        detections=dets,
        mode=_MODES.get(msg.mode, "mode_%d" % msg.mode),
        model_id=msg.model_id,
        target_id=msg.target_id,
        algorithm=msg.algorithm,
        exceeding_ratio=msg.exceeding_ratio,
        missing_ratio=msg.missing_ratio,
        volume_threshold_m3=msg.volume_threshold,
        source_node=source_node,
        robot_id=robot_id,
    )


class BridgeNode:
    def __init__(self):
        config = config_from_params()
        self.bridge = Bridge(config)
        rospy.loginfo("wm_json_bridge: config %s", config)
        rospy.loginfo(
            "wm_json_bridge: journal %s (next seq %d%s), model %s",
            self.bridge.journal.path,
            self.bridge.journal.next_seq,
            ", repaired a torn last line" if self.bridge.journal.repaired else "",
            self.bridge.model_path or "(none)",
        )
        self.pub = rospy.Publisher("world_model_updates", String, queue_size=1000)
        # rospy runs each subscription's callbacks in its own thread; the bridge is one state.
        self._lock = threading.Lock()
        self._publish(self.bridge.startup_docs)
        topics = {"": "inconsistencies"}
        if config.robots:
            topics = {r: config.robot_topic.replace("{robot}", r) for r in config.robots}
        self.subs = [
            rospy.Subscriber(
                topic,
                InconsistencyArray,
                functools.partial(self._on_cycle, robot_id=robot),
                queue_size=100,
            )
            for robot, topic in sorted(topics.items())
        ]
        if config.robots:
            rospy.loginfo("wm_json_bridge: fleet of %d robots: %s", len(topics), topics)

    def _on_cycle(self, msg, robot_id=""):
        source = msg._connection_header.get("callerid", "") if msg._connection_header else ""
        with self._lock:
            self._process(cycle_from_msg(msg, source, robot_id))

    def _process(self, cycle):
        try:
            docs, warnings = self.bridge.process(cycle)
        except OSError as e:
            rospy.logerr_throttle(
                5.0, "wm_json_bridge: journal write failed, cycle dropped: %s" % e
            )
            return
        for w in warnings:
            rospy.logwarn_throttle(5.0, "wm_json_bridge: %s" % w)
        self._publish(docs)

    def _publish(self, docs):
        for doc in docs:
            self.pub.publish(String(data=json.dumps(doc, separators=(",", ":"))))
            if doc.get("text"):
                rospy.loginfo("wm_json_bridge: #%d %s", doc["seq"], doc["text"])


def main():
    exit_if_help("wm_json_bridge", "wm_json_bridge_node", __doc__)
    rospy.init_node("wm_json_bridge")
    try:
        node = BridgeNode()
    except (ValueError, OSError) as e:
        rospy.logfatal("wm_json_bridge: cannot start: %s" % e)
        return 1
    reconnect = MasterReconnect()  # noqa: F841 - its thread re-registers after a roscore restart
    rospy.spin()
    node.bridge.close()
    return 0
