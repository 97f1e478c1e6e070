"""An mOSD capture as a one-frame rosbag in the OpenNI2 layout the octree builder reads, so the
real captures go through the same build_octree as the simulated ones (sensor at the origin).

The captures are exact pinhole projections (fx = fy = 525 px, cx = 319.5, cy = 239.5, fitted to
1e-7 by fit_intrinsics), so z in mm as a 16UC1 image plus that camera_info gives back the points.
The world frame is the camera's optical frame: /tf_static holds world -> optical = identity.
"""
import numpy as np

from .mosd import Capture

OPTICAL_FRAME = "camera_rgb_optical_frame"
STAMP_S = 1_700_000_000.0


def fit_intrinsics(capture, width, height):
    """(fx, fy, cx, cy) [px] by least squares on x/z = (u - cx)/fx, y/z = (v - cy)/fy."""
    v, u = np.mgrid[0:height, 0:width]
    x, y, z = (capture.xyz[:, k].reshape(height, width) for k in range(3))
    ok = np.isfinite(z) & (z > 0)
    out = []
    for pix, coord in ((u, x), (v, y)):
        a = np.column_stack([pix[ok], np.ones(ok.sum())])
        (slope, offset), *_ = np.linalg.lstsq(a, (coord / z)[ok], rcond=None)
        out.append((1.0 / slope, -offset / slope))
    return out[0][0], out[1][0], out[0][1], out[1][1]


def depth_mm(capture, width, height):
    """16UC1 depth image [mm], 0 where there is no reading."""
    z = capture.z.reshape(height, width)
    return np.where(np.isfinite(z), np.round(z * 1000.0), 0).astype(np.uint16)


def write_capture_bag(path, capture: Capture, width=640, height=480, world="world"):
    """Write the capture as one registered depth frame + camera_info + tf into a bag."""
    import rosbag
    import rospy
    from geometry_msgs.msg import TransformStamped
    from sensor_msgs.msg import CameraInfo, Image
    from tf2_msgs.msg import TFMessage

    fx, fy, cx, cy = fit_intrinsics(capture, width, height)
    stamp = rospy.Time.from_sec(STAMP_S)
    tf = TransformStamped()
    tf.header.stamp, tf.header.frame_id, tf.child_frame_id = stamp, world, OPTICAL_FRAME
    tf.transform.rotation.w = 1.0
    info = CameraInfo(width=width, height=height, distortion_model="plumb_bob",
                      D=[0.0] * 5, K=[fx, 0, cx, 0, fy, cy, 0, 0, 1],
                      R=[1, 0, 0, 0, 1, 0, 0, 0, 1], P=[fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0])
    info.header.stamp, info.header.frame_id = stamp, OPTICAL_FRAME
    img = Image(height=height, width=width, encoding="16UC1", is_bigendian=0, step=2 * width,
                data=depth_mm(capture, width, height).tobytes())
    img.header = info.header
    # The builder reads in bag-time order and needs camera_info before the first image: give the
    # info (and tf) an earlier bag time than the image; the header stamps stay equal.
    before = rospy.Time.from_sec(STAMP_S - 0.01)
    with rosbag.Bag(path, "w") as bag:
        bag.write("/tf_static", TFMessage(transforms=[tf]), before)
        bag.write("/tf", TFMessage(transforms=[tf]), before)
        bag.write("/camera/depth_registered/camera_info", info, before)
        bag.write("/camera/depth_registered/image_raw", img, stamp)
