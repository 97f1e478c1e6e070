"""Shared helpers of the detector_node rostests (not a test itself)."""
import array
import os
import sys
import threading
import time

import rospy
from octomap_compat_msgs.msg import Octomap

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import octree_files  # noqa: E402

ROOM = ((0.0, 0.0, 0.0), (1.6, 1.0, 1.0))


def octomap_msg(boxes, res=0.05, frame="world", binary=True, stamp_s=1.0, log_odds=None):
    """A real octree message: free room, the given boxes occupied, built by the pure-Python encoder.
    log_odds: (occupied, free) leaf values of a full (binary=False) tree; None = the clamped ones."""
    voxels = octree_files.voxels_in_box(res, ROOM[0], ROOM[1], False, {})
    for lo, hi in boxes:
        octree_files.voxels_in_box(res, lo, hi, True, voxels)
    msg = Octomap()
    msg.header.frame_id = frame
    msg.header.stamp = rospy.Time.from_sec(stamp_s)
    msg.binary = binary
    msg.id = "OcTree"
    msg.resolution = res
    msg.data = array.array("b", octree_files.tree_body(voxels, binary, *(log_odds or ()))).tolist()
    return msg


class LastMessage:
    """Keeps the last message of a topic and a counter, to wait for fresh output."""

    def __init__(self, topic, msg_type):
        self._lock = threading.Lock()
        self.count = 0
        self.msg = None
        self._sub = rospy.Subscriber(topic, msg_type, self._callback, queue_size=10)

    def _callback(self, msg):
        with self._lock:
            self.msg = msg
            self.count += 1

    def wait_for(self, predicate, after_count=0, timeout_s=20.0):
        """Returns the first message after `after_count` for which predicate holds, or None."""
        deadline = time.time() + timeout_s
        while time.time() < deadline and not rospy.is_shutdown():
            with self._lock:
                msg, count = self.msg, self.count
            if msg is not None and count > after_count and predicate(msg):
                return msg
            time.sleep(0.05)
        return None


def kinds(msg):
    return sorted(item.kind for item in msg.inconsistencies)
