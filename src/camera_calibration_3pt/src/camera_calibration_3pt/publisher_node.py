"""publish_calibration: the stored ee_link -> camera_link on /tf_static, reloaded when the file changes."""
import os

import rospy
from scd_common.node_help import exit_if_help
import tf2_ros
from geometry_msgs.msg import TransformStamped

from .files import Calibration, FileFormatError


class CalibrationPublisher:
    """Polls the calibration file; (re)publishes the static transform whenever it changes."""

    def __init__(self, path: str, period_s: float):
        self.path = os.path.expanduser(path)
        self.broadcaster = tf2_ros.StaticTransformBroadcaster()
        self.mtime = None
        self.check()
        self.timer = rospy.Timer(rospy.Duration(period_s), lambda _e: self.check())

    def check(self):
        try:
            mtime = os.stat(self.path).st_mtime_ns
        except OSError:
            rospy.logwarn_throttle(10.0, "publish_calibration: %s does not exist yet (run phase 3); waiting", self.path)
            return
        if mtime == self.mtime:
            return
        self.mtime = mtime
        try:
            calibration = Calibration.load(self.path)
        except FileFormatError as err:
            rospy.logerr("publish_calibration: not publishing: %s", err)
            return
        self.broadcaster.sendTransform(to_transform(calibration))
        rospy.loginfo("publish_calibration: %s -> %s from %s: translation %s rotation %s", calibration.parent_frame,
                      calibration.child_frame, self.path, list(calibration.pose.translation),
                      list(calibration.pose.rotation))


def to_transform(calibration: Calibration) -> TransformStamped:
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id, t.child_frame_id = calibration.parent_frame, calibration.child_frame
    (t.transform.translation.x, t.transform.translation.y, t.transform.translation.z) = calibration.pose.translation
    (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
     t.transform.rotation.w) = calibration.pose.rotation
    return t


def main():
    exit_if_help("camera_calibration_3pt", "publish_calibration", __doc__)
    rospy.init_node("publish_calibration")
    path = rospy.get_param("~calibration_file", "calibration.yaml")
    period_s = float(rospy.get_param("~reload_period_s", 1.0))
    if period_s <= 0:
        rospy.logfatal("publish_calibration: reload_period_s must be > 0, got %s", period_s)
        return 1
    CalibrationPublisher(path, period_s)
    rospy.spin()
    return 0
