#!/usr/bin/env python3
"""detector_node given target maps at exactly its max_rate_hz: each map gets a cycle of its own.
Pacing by "a period since the last start" lost one map in four or five this way (a map that came a
millisecond early waited a tick, and the waits added up): live, an update a frame later."""
import os
import sys
import threading
import unittest

import rospy
import rostest
from octomap_compat_msgs.msg import Octomap
from scd_msgs.msg import InconsistencyArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from detector_test_common import octomap_msg  # noqa: E402

RATE_HZ = 5.0  # the node's max_rate_hz (detector_paced.test)
MAPS = 30
BOX = ((1.0, 0.5, 0.0), (1.2, 0.7, 0.3))


class DetectorPacedAtItsRate(unittest.TestCase):
    def test_every_map_at_max_rate_gets_a_cycle(self):
        rospy.init_node("detector_paced_rostest")
        stamps, lock = set(), threading.Lock()

        def on_cycle(msg):
            with lock:
                stamps.add(msg.header.stamp.to_sec())

        rospy.Subscriber("/detector/inconsistencies", InconsistencyArray, on_cycle, queue_size=50)
        model = rospy.Publisher("/model_octomap", Octomap, queue_size=1, latch=True)
        target = rospy.Publisher("/target_octomap", Octomap, queue_size=1)
        model.publish(octomap_msg([], stamp_s=0.5))
        maps = [octomap_msg([BOX], stamp_s=1.0 + i) for i in range(MAPS + 1)]
        while target.get_num_connections() == 0 and not rospy.is_shutdown():
            rospy.sleep(0.05)
        rospy.sleep(1.0)
        target.publish(maps[0])  # model and first map in: cycles from here on run on the maps' clock
        rospy.sleep(1.0)
        rate = rospy.Rate(RATE_HZ)
        for msg in maps[1:]:
            target.publish(msg)
            rate.sleep()
        rospy.sleep(1.0)
        with lock:
            cycled = len([s for s in stamps if s >= 2.0])
        # All but the odd one a loaded machine delays past the next map.
        self.assertGreaterEqual(cycled, MAPS - 2, "%d of %d maps got a cycle" % (cycled, MAPS))


if __name__ == "__main__":
    rostest.rosrun("spatial_change_detection", "detector_paced", DetectorPacedAtItsRate)
