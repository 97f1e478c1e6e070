"""Read a bag's clouds and depth images and bring them into one frame via the bag's own tf.

Uses rosbag and tf2 (no rospy node). Depth images are paired with the latest camera_info of the
same camera namespace (``.../image_raw`` -> ``.../camera_info``).
"""
from dataclasses import dataclass, field
from typing import Callable, Iterator, List, Optional, Tuple

import genpy
from geometry_msgs.msg import Quaternion, TransformStamped, Vector3
import numpy as np
import rosbag
import tf2_py

from .cloud_math import depth_to_points, transform_points
from .msg_conv import ConversionError, cloud_to_xyz, depth_image_to_m

CLOUD_TYPE = "sensor_msgs/PointCloud2"
IMAGE_TYPE = "sensor_msgs/Image"
INFO_TYPE = "sensor_msgs/CameraInfo"
TF_TOPICS = ("/tf", "/tf_static")


@dataclass
class Stats:
    """What happened to each message: used, or skipped and why."""

    used: int = 0
    no_tf: int = 0
    no_camera_info: int = 0
    bad_message: int = 0
    errors: List[str] = field(default_factory=list)

    def note(self, kind: str, text: str) -> None:
        setattr(self, kind, getattr(self, kind) + 1)
        if len(self.errors) < 5:  # enough to diagnose, short enough to print
            self.errors.append(text)


def camera_info_topic(image_topic: str) -> str:
    """``/camera/depth_registered/image_raw`` -> ``/camera/depth_registered/camera_info``."""
    return image_topic.rsplit("/", 1)[0] + "/camera_info"


def load_tf(bag: rosbag.Bag) -> tf2_py.BufferCore:
    """A tf buffer holding every /tf and /tf_static transform of the bag."""
    start, end = bag.get_start_time(), bag.get_end_time()
    buffer = tf2_py.BufferCore(genpy.Duration(max(end - start, 0.0) + 60.0))
    for topic, msg, _ in bag.read_messages(topics=list(TF_TOPICS)):
        for transform in (_as_transform_stamped(t) for t in msg.transforms):
            if topic == "/tf_static":
                buffer.set_transform_static(transform, "bag")
            else:
                buffer.set_transform(transform, "bag")
    return buffer


def _as_transform_stamped(t) -> TransformStamped:
    """Copy a bag-decoded transform into the real message class (tf2 checks the types)."""
    out = TransformStamped()
    out.header.frame_id, out.header.stamp, out.child_frame_id = t.header.frame_id, t.header.stamp, t.child_frame_id
    tr, rot = t.transform.translation, t.transform.rotation
    out.transform.translation = Vector3(tr.x, tr.y, tr.z)
    out.transform.rotation = Quaternion(rot.x, rot.y, rot.z, rot.w)
    return out


def select_topics(bag: rosbag.Bag, clouds: Optional[List[str]], depths: Optional[List[str]]
                  ) -> Tuple[List[str], List[str]]:
    """Default: every PointCloud2 topic, and every Image topic that has a sibling camera_info
    and a depth encoding (image topics named ``*depth*``)."""
    types = bag.get_type_and_topic_info().topics
    if clouds is None:
        clouds = sorted(t for t, info in types.items() if info.msg_type == CLOUD_TYPE)
    if depths is None:
        depths = sorted(t for t, info in types.items()
                        if info.msg_type == IMAGE_TYPE and "depth" in t
                        and camera_info_topic(t) in types)
    return clouds, depths


def _lookup(buffer, target_frame, msg):
    stamp = msg.header.stamp
    t = buffer.lookup_transform_core(target_frame, msg.header.frame_id, stamp)
    tr, rot = t.transform.translation, t.transform.rotation
    return (tr.x, tr.y, tr.z), (rot.x, rot.y, rot.z, rot.w)


def iter_world_points(bag: rosbag.Bag, buffer, target_frame: str, clouds: List[str], depths: List[str],
                      stats: Stats, pixel_stride: int = 4, max_range_m: float = np.inf,
                      progress: Optional[Callable[[], None]] = None) -> Iterator[np.ndarray]:
    """Yield one (N, 3) array [m, target_frame] per usable cloud / depth image of the bag."""
    infos = _first_camera_infos(bag, depths)
    wanted = list(clouds) + list(depths) + list(infos)
    for topic, msg, _ in bag.read_messages(topics=wanted):
        if topic in infos and topic not in depths:
            infos[topic] = msg
            continue
        if progress:
            progress()
        points = _points_in_sensor_frame(topic, msg, clouds, infos, stats, pixel_stride, max_range_m)
        if points is None:
            continue
        try:
            translation, rotation = _lookup(buffer, target_frame, msg)
        except (tf2_py.LookupException, tf2_py.ExtrapolationException, tf2_py.ConnectivityException) as err:
            stats.note("no_tf", f"{topic} at {msg.header.stamp.to_sec():.3f}: {err}")
            continue
        stats.used += 1
        yield transform_points(points, translation, rotation)


def _first_camera_infos(bag, depths):
    """The first camera_info of each depth camera: intrinsics do not change during a recording,
    and an image recorded just before its first camera_info would otherwise be lost."""
    infos = {camera_info_topic(t): None for t in depths}
    if not infos:
        return infos  # read_messages(topics=[]) would read every topic
    for topic, msg, _ in bag.read_messages(topics=list(infos)):
        if infos[topic] is None:
            infos[topic] = msg
        if all(v is not None for v in infos.values()):
            break
    return infos


def _points_in_sensor_frame(topic, msg, clouds, infos, stats, stride, max_range_m):
    try:
        if topic in clouds:
            points = cloud_to_xyz(msg)
            if np.isfinite(max_range_m):
                points = points[np.linalg.norm(points, axis=1) <= max_range_m]
            return points
        info = infos.get(camera_info_topic(topic))
        if info is None:
            stats.note("no_camera_info", f"{topic}: no camera_info yet")
            return None
        fx, fy, cx, cy = info.K[0], info.K[4], info.K[2], info.K[5]
        if fx <= 0 or fy <= 0:
            stats.note("bad_message", f"{topic}: camera_info has fx/fy <= 0")
            return None
        return depth_to_points(depth_image_to_m(msg), fx, fy, cx, cy, stride, 0.0, max_range_m)
    except ConversionError as err:
        stats.note("bad_message", f"{topic}: {err}")
        return None
