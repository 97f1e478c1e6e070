"""Tiny synthetic bags for the merge tests: a depth camera looking down at a floor from two poses.

Shared by the pytest and the rostest; not collected by pytest (no test_ prefix).
"""

import genpy
import numpy as np
import rosbag
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import CameraInfo, Image
from tf2_msgs.msg import TFMessage

from region_definition_tool.msg_conv import xyz_to_cloud

WIDTH, HEIGHT, FX, CX, CY = 32, 24, 30.0, 15.5, 11.5
FLOOR_DISTANCE_M = 1.5
DEPTH_TOPIC = "/camera/depth_registered/image_raw"
INFO_TOPIC = "/camera/depth_registered/camera_info"


def _tf(parent, child, stamp, xyz, xyzw):
    t = TransformStamped()
    t.header.frame_id, t.header.stamp, t.child_frame_id = parent, stamp, child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = xyz
    (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w) = xyzw
    return t


def _depth_image(stamp):
    depth_mm = np.full((HEIGHT, WIDTH), int(FLOOR_DISTANCE_M * 1000), dtype="<u2")
    depth_mm[0, 0] = 0  # an invalid pixel, as real sensors have
    msg = Image(height=HEIGHT, width=WIDTH, encoding="16UC1", is_bigendian=0, step=WIDTH * 2,
                data=depth_mm.tobytes())
    msg.header.stamp, msg.header.frame_id = stamp, "camera_depth_optical_frame"
    return msg


def _info(stamp):
    msg = CameraInfo(width=WIDTH, height=HEIGHT, K=[FX, 0, CX, 0, FX, CY, 0, 0, 1])
    msg.header.stamp, msg.header.frame_id = stamp, "camera_depth_optical_frame"
    return msg


def write_floor_bag(path, with_cloud=False):
    """Two depth frames 1.5 m above a floor at z = 0, the camera shifted 1 m in x between them.

    The optical frame looks straight down (z_optical = -z_world). With ``with_cloud`` the same
    floor also arrives once as a PointCloud2 in the optical frame.
    """
    down = (1.0, 0.0, 0.0, 0.0)  # 180 deg about x: optical z points to world -z
    with rosbag.Bag(path, "w") as bag:
        t0 = genpy.Time(100)
        static = _tf("ee_link", "camera_depth_optical_frame", t0, (0, 0, 0), down)
        bag.write("/tf_static", TFMessage([static]), t0)
        for i, x in enumerate((0.0, 1.0)):
            stamp = genpy.Time(100 + i)
            for dt in (-0.05, 0.0, 0.05):  # bracket the image stamp so tf can interpolate
                s = stamp + genpy.Duration(dt)
                bag.write("/tf", TFMessage([_tf("world", "ee_link", s, (x, 0.0, FLOOR_DISTANCE_M),
                                                (0, 0, 0, 1))]), s)
            bag.write(INFO_TOPIC, _info(stamp), stamp)
            bag.write(DEPTH_TOPIC, _depth_image(stamp), stamp)
        if with_cloud:
            stamp = genpy.Time(101)
            points = np.array([[0.0, 0.0, FLOOR_DISTANCE_M], [0.2, 0.1, FLOOR_DISTANCE_M]])
            cloud = xyz_to_cloud(points, _info(stamp).header)
            bag.write("/camera/depth_registered/points", cloud, stamp)


def expected_floor_extent():
    """x/y half-extent [m] of one frame's footprint on the floor."""
    return (WIDTH / 2.0) * FLOOR_DISTANCE_M / FX, (HEIGHT / 2.0) * FLOOR_DISTANCE_M / FX
