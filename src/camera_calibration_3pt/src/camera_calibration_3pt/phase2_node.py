"""Phase 2: collect the same points clicked in RViz ("Publish Point" -> /clicked_point)."""
from dataclasses import dataclass
import os
import threading

import numpy as np
import rospy
from scd_common.node_help import exit_if_help
import tf2_ros
from geometry_msgs.msg import PointStamped
from std_srvs.srv import Trigger, TriggerResponse
from visualization_msgs.msg import MarkerArray

from .files import CameraPoints, FileFormatError, ToolPoints
from .ros_glue import lookup_pose, point_markers
from .solver import DegenerateError, check_point_spread


@dataclass
class Phase2Config:
    """Private params of phase2_click_camera_points (same names)."""

    world_frame: str = "world"
    ee_frame: str = "ee_link"
    camera_frame: str = "camera_link"
    tool_points_file: str = "calibration_tool_points.yaml"   # phase 1 output: how many points
    num_points: int = 3                                       # used when that file is missing
    min_point_distance_m: float = 0.05
    min_line_distance_m: float = 0.02
    output_file: str = "calibration_camera_points.yaml"
    tf_timeout_s: float = 1.0

    def validate(self):
        if self.num_points < 3:
            raise ValueError(f"num_points must be >= 3, got {self.num_points}")
        if self.min_point_distance_m <= 0 or self.min_line_distance_m <= 0 or self.tf_timeout_s <= 0:
            raise ValueError("min_point_distance_m, min_line_distance_m and tf_timeout_s must be > 0")


class Phase2Collector:
    """Turns each click into (camera point, T_world_ee at the click) and writes YAML when complete."""

    def __init__(self, config: Phase2Config):
        self.config = config
        self.expected = self._expected_count()
        self.result = CameraPoints(world_frame=config.world_frame, ee_frame=config.ee_frame,
                                   camera_frame=config.camera_frame)
        self.lock = threading.Lock()
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.marker_pub = rospy.Publisher("~points", MarkerArray, queue_size=1, latch=True)
        rospy.Service("~reset", Trigger, lambda _req: TriggerResponse(*self.reset()))
        rospy.Subscriber("clicked_point", PointStamped, self.on_click, queue_size=10)
        self._instruct()

    def _expected_count(self):
        path = os.path.expanduser(self.config.tool_points_file)
        if path and os.path.exists(path):
            try:
                return len(ToolPoints.load(path).points)
            except FileFormatError as err:
                rospy.logerr("phase 2: %s; expecting %d points", err, self.config.num_points)
        return self.config.num_points

    def _instruct(self):
        n = len(self.result.camera) + 1
        if n <= self.expected:
            rospy.loginfo("phase 2: in RViz use 'Publish Point' on point %d of %d (same order as phase 1); keep "
                          "the arm still while clicking", n, self.expected)

    def on_click(self, msg: PointStamped):
        with self.lock:
            if len(self.result.camera) >= self.expected:
                rospy.logwarn("phase 2: already have %d points; ignoring click (call ~reset to redo)", self.expected)
                return
            try:
                camera_point, ee_pose = self._resolve(msg)
                check_point_spread(self.result.camera + [camera_point], self.config.min_point_distance_m,
                                   self.config.min_line_distance_m)
            except (tf2_ros.TransformException, DegenerateError) as err:
                rospy.logwarn("phase 2: click refused: %s", err)
                return
            self.result.camera.append(camera_point)
            self.result.ee_poses.append(ee_pose)
            self.marker_pub.publish(point_markers(self.config.camera_frame, self.result.camera, (0, 0.8, 1, 1),
                                                  "camera_points"))
            rospy.loginfo("phase 2: point %d at %s m (%s)", len(self.result.camera),
                          [round(v, 4) for v in camera_point], self.config.camera_frame)
            if len(self.result.camera) == self.expected:
                self._finish()
            else:
                self._instruct()

    def _resolve(self, msg):
        """The click in the camera frame and T_world_ee, both at the click's stamp."""
        stamp = msg.header.stamp if msg.header.stamp != rospy.Time() else rospy.Time(0)
        to_camera = lookup_pose(self.buffer, self.config.camera_frame, msg.header.frame_id, stamp,
                                self.config.tf_timeout_s)
        p = np.array([msg.point.x, msg.point.y, msg.point.z])
        camera_point = tuple(float(v) for v in to_camera.matrix() @ p + np.asarray(to_camera.translation))
        ee_pose = lookup_pose(self.buffer, self.config.world_frame, self.config.ee_frame, stamp,
                              self.config.tf_timeout_s)
        return camera_point, ee_pose

    def _finish(self):
        try:
            self.result.save(self.config.output_file)
            rospy.loginfo("phase 2 done: %d points written to %s. Next: phase 3.", self.expected,
                          self.config.output_file)
        except FileFormatError as err:
            rospy.logerr("phase 2: %s", err)

    def reset(self):
        with self.lock:
            self.result.camera.clear()
            self.result.ee_poses.clear()
        self._instruct()
        return True, "cleared"


def load_config() -> Phase2Config:
    d = Phase2Config()
    config = Phase2Config(
        world_frame=rospy.get_param("~world_frame", d.world_frame), ee_frame=rospy.get_param("~ee_frame", d.ee_frame),
        camera_frame=rospy.get_param("~camera_frame", d.camera_frame),
        tool_points_file=rospy.get_param("~tool_points_file", d.tool_points_file),
        num_points=int(rospy.get_param("~num_points", d.num_points)),
        min_point_distance_m=float(rospy.get_param("~min_point_distance_m", d.min_point_distance_m)),
        min_line_distance_m=float(rospy.get_param("~min_line_distance_m", d.min_line_distance_m)),
        output_file=rospy.get_param("~output_file", d.output_file),
        tf_timeout_s=float(rospy.get_param("~tf_timeout_s", d.tf_timeout_s)))
    config.validate()
    return config


def main():
    exit_if_help("camera_calibration_3pt", "phase2_click_camera_points", __doc__)
    rospy.init_node("phase2_click_camera_points")
    try:
        config = load_config()
    except (ValueError, TypeError) as err:
        rospy.logfatal("phase 2: bad parameters: %s", err)
        return 1
    rospy.loginfo("phase 2: %s", config)
    Phase2Collector(config)
    rospy.spin()
    return 0
