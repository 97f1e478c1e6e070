#!/usr/bin/env python3
"""rostest: phase 1 on a simulated arm tf, phase 2 on simulated clicks, phase 3 -> /tf_static."""
import os
import subprocess
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PointStamped, TransformStamped
from std_srvs.srv import Trigger
from tf2_msgs.msg import TFMessage

from camera_calibration_3pt.files import CameraPoints, ToolPoints
from camera_calibration_3pt.solver import Pose, rotation_angle_deg
from scd_common.rotations import matrix_from_quaternion, quaternion_from_matrix
from scd_common.testing import polling

TIP_OFFSET = np.array([0.0, 0.0, 0.12])             # tool tip in ee_link (matches the .test)
TRUE_EE_CAM = Pose((0.06, -0.03, 0.05), quaternion_from_matrix(matrix_from_quaternion((0.05, 0.2, -0.1, 0.97))))
CAM_OPTICAL = Pose((0, 0, 0), (-0.5, 0.5, -0.5, 0.5))  # camera_link -> camera_depth_optical_frame
PLANE = [np.array(p) for p in ([0.6, -0.2, 0.8], [0.95, -0.15, 0.8], [0.65, 0.15, 0.8])]
DOWN = quaternion_from_matrix(np.diag([1.0, -1.0, -1.0]))  # tool z pointing at the floor


def wait_for(predicate, timeout_s=15.0, what="condition"):
    return polling.wait_for(predicate, timeout_s, what, stop=rospy.is_shutdown)


def compose(a: Pose, b: Pose) -> Pose:
    r = a.matrix() @ b.matrix()
    return Pose(tuple(a.matrix() @ np.asarray(b.translation) + np.asarray(a.translation)), quaternion_from_matrix(r))


class SimulatedArm:
    """Broadcasts world -> ee_link at 50 Hz; ``move_to`` returns once the new pose is on tf."""

    def __init__(self):
        self.pose = Pose((0.5, 0.0, 1.2), DOWN)
        self.broadcaster = tf2_ros.TransformBroadcaster()
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        threading.Thread(target=self._run, daemon=True).start()

    def _run(self):
        rate = rospy.Rate(50)
        while not rospy.is_shutdown():
            t = TransformStamped()
            t.header.stamp, t.header.frame_id, t.child_frame_id = rospy.Time.now(), "world", "ee_link"
            pose = self.pose
            t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = pose.translation
            (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
             t.transform.rotation.w) = pose.rotation
            self.broadcaster.sendTransform(t)
            rate.sleep()

    def move_to(self, pose: Pose):
        self.pose = pose

        def arrived():
            try:
                t = self.buffer.lookup_transform("world", "ee_link", rospy.Time(0)).transform.translation
            except tf2_ros.TransformException:
                return False
            return np.allclose([t.x, t.y, t.z], pose.translation, atol=1e-9)
        wait_for(arrived, what="arm pose on tf")
        time.sleep(0.1)  # the nodes' tf buffers see it too

    def touch(self, point):
        """Put the tool tip on ``point`` [world]."""
        r = matrix_from_quaternion(DOWN)
        self.move_to(Pose(tuple(np.asarray(point) - r @ TIP_OFFSET), DOWN))


class CalibrationPhasesTest(unittest.TestCase):
    def test_three_phases_end_with_the_true_static_transform(self):
        directory = rospy.get_param("/calibration_rostest/dir")
        arm = SimulatedArm()
        rospy.wait_for_service("/phase1/record")
        record = rospy.ServiceProxy("/phase1/record", Trigger)

        # Phase 1: touch the plane; a collinear and a too-close point are refused.
        arm.touch(PLANE[0])
        self.assertTrue(record().success)
        arm.touch(PLANE[0] + [0.01, 0.0, 0.0])
        refused = record()
        self.assertFalse(refused.success)
        self.assertIn("mm apart", refused.message)
        arm.touch(PLANE[1])
        self.assertTrue(record().success)
        arm.touch(2 * PLANE[1] - PLANE[0])  # on the line through points 1 and 2
        refused = record()
        self.assertFalse(refused.success)
        self.assertIn("collinear", refused.message)
        arm.touch(PLANE[2])
        done = record()
        self.assertTrue(done.success, done.message)
        tool = ToolPoints.load(os.path.join(directory, "tool_points.yaml"))
        self.assertTrue(np.allclose(tool.points, PLANE, atol=1e-6))

        # Phase 2: the arm looks at the plane (moving between clicks); clicks in the optical frame.
        clicks = rospy.Publisher("/clicked_point", PointStamped, queue_size=10)
        wait_for(lambda: clicks.get_num_connections() > 0, what="phase 2 subscriber")
        viewing = [Pose((0.3, -0.4, 1.5), DOWN), Pose((0.3, -0.4, 1.5), DOWN), Pose((0.2, -0.3, 1.45), DOWN)]
        for pose, point in zip(viewing, PLANE):
            arm.move_to(pose)
            world_optical = compose(compose(pose, TRUE_EE_CAM), CAM_OPTICAL)
            p = world_optical.inverse_apply(point)
            msg = PointStamped()
            msg.header.stamp, msg.header.frame_id = rospy.Time.now(), "camera_depth_optical_frame"
            msg.point.x, msg.point.y, msg.point.z = p
            clicks.publish(msg)
            time.sleep(0.3)
        camera_file = os.path.join(directory, "camera_points.yaml")
        wait_for(lambda: os.path.exists(camera_file), what="phase 2 file")
        self.assertEqual(len(CameraPoints.load(camera_file).camera), 3)

        # Phase 3: solve; publish_calibration picks the file up and puts it on /tf_static.
        out = subprocess.run(["rosrun", "camera_calibration_3pt", "phase3_solve",
                              "--tool-points", os.path.join(directory, "tool_points.yaml"),
                              "--camera-points", camera_file, "-o", os.path.join(directory, "calibration.yaml")],
                             capture_output=True, text=True, timeout=60)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("residuals [mm]", out.stdout)
        t = wait_for(lambda: self._static("ee_link", "camera_link"), what="ee_link -> camera_link on /tf_static")
        got = Pose((t.translation.x, t.translation.y, t.translation.z),
                   (t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w))
        self.assertLess(np.linalg.norm(np.subtract(got.translation, TRUE_EE_CAM.translation)), 1e-3)
        self.assertLess(rotation_angle_deg(got.matrix(), TRUE_EE_CAM.matrix()), 0.1)

    def _static(self, parent, child):
        with self.static_lock:
            t = self.static_seen.get((parent, child))
        return t.transform if t is not None else None

    def setUp(self):
        # Every latched /tf_static publisher (ours and the node's) delivers its own message.
        self.static_seen, self.static_lock = {}, threading.Lock()
        rospy.Subscriber("/tf_static", TFMessage, self._on_static)
        optical = TransformStamped()
        optical.header.stamp, optical.header.frame_id = rospy.Time.now(), "camera_link"
        optical.child_frame_id = "camera_depth_optical_frame"
        (optical.transform.rotation.x, optical.transform.rotation.y, optical.transform.rotation.z,
         optical.transform.rotation.w) = CAM_OPTICAL.rotation
        self.static_broadcaster = tf2_ros.StaticTransformBroadcaster()
        self.static_broadcaster.sendTransform(optical)

    def _on_static(self, msg):
        with self.static_lock:
            for t in msg.transforms:
                self.static_seen[(t.header.frame_id, t.child_frame_id)] = t


if __name__ == "__main__":
    rospy.init_node("calibration_rostest")
    rostest.rosrun("camera_calibration_3pt", "calibration_phases", CalibrationPhasesTest)
