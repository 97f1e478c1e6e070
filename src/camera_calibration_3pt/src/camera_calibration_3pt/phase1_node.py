"""Phase 1: record the tool-tip position in the world frame at three (or more) touched points."""
from dataclasses import dataclass, field
import sys
import threading
from typing import List

import numpy as np
import rospy
from scd_common.node_help import exit_if_help
import tf2_ros
from std_srvs.srv import Trigger, TriggerResponse
from visualization_msgs.msg import MarkerArray

from .files import FileFormatError, ToolPoints
from .ros_glue import lookup_pose, point_markers
from .solver import DegenerateError, check_point_spread


@dataclass
class Phase1Config:
    """Private params of phase1_record_tool_points (same names)."""

    world_frame: str = "world"
    tip_frame: str = "ee_link"
    tip_offset_m: List[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])  # tip in tip_frame
    num_points: int = 3
    min_point_distance_m: float = 0.05
    min_line_distance_m: float = 0.02
    output_file: str = "calibration_tool_points.yaml"
    use_keyboard: bool = True          # Enter on the console records (only if stdin is a terminal)
    tf_timeout_s: float = 1.0

    def validate(self):
        if self.num_points < 3:
            raise ValueError(f"num_points must be >= 3, got {self.num_points}")
        if len(self.tip_offset_m) != 3:
            raise ValueError("tip_offset_m must be [x, y, z]")
        if self.min_point_distance_m <= 0 or self.min_line_distance_m <= 0 or self.tf_timeout_s <= 0:
            raise ValueError("min_point_distance_m, min_line_distance_m and tf_timeout_s must be > 0")


class Phase1Recorder:
    """Records points on request (service or Enter), refusing degenerate ones, then writes YAML."""

    def __init__(self, config: Phase1Config):
        self.config = config
        self.points = []
        self.lock = threading.Lock()
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.marker_pub = rospy.Publisher("~points", MarkerArray, queue_size=1, latch=True)
        rospy.Service("~record", Trigger, lambda _req: TriggerResponse(*self.record()))
        rospy.Service("~reset", Trigger, lambda _req: TriggerResponse(*self.reset()))
        self._instruct()

    def _instruct(self):
        n = len(self.points) + 1
        if n <= self.config.num_points:
            rospy.loginfo("phase 1: touch point %d of %d on the reference plane with the tool tip, then press "
                          "Enter or call %s", n, self.config.num_points, rospy.resolve_name("~record"))

    def record(self):
        """Record one point; returns (success, message)."""
        with self.lock:
            if len(self.points) >= self.config.num_points:
                return False, f"already have {len(self.points)} points; call ~reset to start again"
            try:
                tip = self._tip_position()
                check_point_spread(self.points + [tip], self.config.min_point_distance_m,
                                   self.config.min_line_distance_m)
            except (tf2_ros.TransformException, DegenerateError) as err:
                rospy.logwarn("phase 1: point refused: %s", err)
                return False, f"point refused: {err}"
            self.points.append(tip)
            self.marker_pub.publish(point_markers(self.config.world_frame, self.points, (1, 0.5, 0, 1),
                                                  "tool_points"))
            message = f"point {len(self.points)} at {[round(v, 4) for v in tip]} m"
            rospy.loginfo("phase 1: recorded %s", message)
            if len(self.points) == self.config.num_points:
                return self._finish(message)
            self._instruct()
            return True, message

    def _tip_position(self):
        pose = lookup_pose(self.buffer, self.config.world_frame, self.config.tip_frame, rospy.Time.now(),
                           self.config.tf_timeout_s)
        tip = pose.matrix() @ np.asarray(self.config.tip_offset_m) + np.asarray(pose.translation)
        return tuple(float(v) for v in tip)

    def _finish(self, message):
        try:
            ToolPoints(list(self.points), self.config.world_frame, self.config.tip_frame).save(self.config.output_file)
        except FileFormatError as err:
            rospy.logerr("phase 1: %s", err)
            return False, str(err)
        rospy.loginfo("phase 1 done: %d points written to %s. Next: phase 2.", len(self.points),
                      self.config.output_file)
        return True, f"{message}; wrote {self.config.output_file}"

    def reset(self):
        with self.lock:
            self.points = []
        self.marker_pub.publish(point_markers(self.config.world_frame, [], (1, 0.5, 0, 1), "tool_points"))
        self._instruct()
        return True, "cleared"

    def keyboard_loop(self):
        """Enter records a point (runs in a daemon thread)."""
        while not rospy.is_shutdown():
            if not sys.stdin.readline():
                return  # stdin closed
            self.record()


def load_config() -> Phase1Config:
    d = Phase1Config()
    config = Phase1Config(
        world_frame=rospy.get_param("~world_frame", d.world_frame),
        tip_frame=rospy.get_param("~tip_frame", d.tip_frame),
        tip_offset_m=[float(v) for v in rospy.get_param("~tip_offset_m", d.tip_offset_m)],
        num_points=int(rospy.get_param("~num_points", d.num_points)),
        min_point_distance_m=float(rospy.get_param("~min_point_distance_m", d.min_point_distance_m)),
        min_line_distance_m=float(rospy.get_param("~min_line_distance_m", d.min_line_distance_m)),
        output_file=rospy.get_param("~output_file", d.output_file),
        use_keyboard=bool(rospy.get_param("~use_keyboard", d.use_keyboard)),
        tf_timeout_s=float(rospy.get_param("~tf_timeout_s", d.tf_timeout_s)))
    config.validate()
    return config


def main():
    exit_if_help("camera_calibration_3pt", "phase1_record_tool_points", __doc__)
    rospy.init_node("phase1_record_tool_points")
    try:
        config = load_config()
    except (ValueError, TypeError) as err:
        rospy.logfatal("phase 1: bad parameters: %s", err)
        return 1
    rospy.loginfo("phase 1: %s", config)
    recorder = Phase1Recorder(config)
    if config.use_keyboard and sys.stdin is not None and sys.stdin.isatty():
        threading.Thread(target=recorder.keyboard_loop, daemon=True).start()
    elif config.use_keyboard:
        rospy.loginfo("phase 1: stdin is not a terminal; use the ~record service (or launch-prefix an xterm)")
    rospy.spin()
    return 0
