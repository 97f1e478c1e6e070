"""tf_filter_relay: republish a bag's tf without the transforms we calibrate ourselves.

A recorded bag carries its own ee_link -> camera_link; to verify *our* calibration on it, play the
bag with /tf and /tf_static remapped to ``tf_in`` / ``tf_static_in`` and let this node forward all
other transforms to /tf and /tf_static.
"""
import rospy
from scd_common.node_help import exit_if_help
from tf2_msgs.msg import TFMessage


class TfFilterRelay:
    def __init__(self, drop_child_frames):
        self.drop = set(drop_child_frames)
        self.static = {}
        self.pub = rospy.Publisher("/tf", TFMessage, queue_size=100)
        self.static_pub = rospy.Publisher("/tf_static", TFMessage, queue_size=10, latch=True)
        rospy.Subscriber("tf_in", TFMessage, self.on_tf, queue_size=100)
        rospy.Subscriber("tf_static_in", TFMessage, self.on_static, queue_size=10)

    def _kept(self, msg):
        return [t for t in msg.transforms if t.child_frame_id not in self.drop]

    def on_tf(self, msg):
        kept = self._kept(msg)
        if kept:
            self.pub.publish(TFMessage(kept))

    def on_static(self, msg):
        # /tf_static is latched per publisher: keep every static transform seen and send them all.
        for t in self._kept(msg):
            self.static[t.child_frame_id] = t
        if self.static:
            self.static_pub.publish(TFMessage(list(self.static.values())))


def main():
    exit_if_help("camera_calibration_3pt", "tf_filter_relay", __doc__)
    rospy.init_node("tf_filter_relay")
    drop = rospy.get_param("~drop_child_frames", ["camera_link"])
    rospy.loginfo("tf_filter_relay: dropping transforms to %s", drop)
    TfFilterRelay(drop)
    rospy.spin()
    return 0
