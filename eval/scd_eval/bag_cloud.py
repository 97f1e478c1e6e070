"""Merge the depth frames of a recording into one world-frame cloud (the prototype's input).

The one module of the core that needs ROS (rosbag and tf2 to read a bag); imported lazily by the
driver. Depth is the registered 16UC1 [mm] image; the camera pose comes from /tf and /tf_static at
each image's stamp, as depth_image_proc + a tf listener would give it.
"""
import warnings

import numpy as np

DEPTH_TOPIC = "/camera/depth_registered/image_raw"
INFO_TOPIC = "/camera/depth_registered/camera_info"


def _matrix(transform):
    """4x4 from a geometry_msgs/Transform."""
    q, t = transform.rotation, transform.translation
    x, y, z, w = q.x, q.y, q.z, q.w
    rot = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                    [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                    [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = rot, [t.x, t.y, t.z]
    return out


def depth_points(depth_mm, k, stride=1):
    """(N, 3) optical-frame points [m] of a depth image; zero depth is no reading."""
    d = depth_mm[::stride, ::stride].astype(np.float64) / 1000.0
    v, u = np.mgrid[0:depth_mm.shape[0]:stride, 0:depth_mm.shape[1]:stride]
    ok = d > 0
    z = d[ok]
    x = (u[ok] - k[0, 2]) * z / k[0, 0]
    y = (v[ok] - k[1, 2]) * z / k[1, 1]
    return np.column_stack([x, y, z])


def voxel_filter(points, leaf_m):
    """One point (the mean) per cubic voxel of edge leaf_m [m]."""
    if len(points) == 0:
        return points
    keys = np.floor(points / leaf_m).astype(np.int64)
    _, inverse, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    sums = np.zeros((len(counts), 3))
    np.add.at(sums, inverse.ravel(), points)
    return sums / counts[:, None]


def merged_cloud(bag_path, world_frame="world", leaf_m=0.01, crop=None, stride=1):
    """(N, 3) world points of every depth frame of a bag, voxel-filtered at leaf_m [m].

    crop: optional (min, max) world box [m] to keep. Raises RuntimeError without depth frames
    or when a frame's pose is not in tf.
    """
    import rosbag
    import rospy
    import tf2_py   # BufferCore: tf2_ros.Buffer would look for a master

    buf = tf2_py.BufferCore(rospy.Duration(3600.0))
    frames, k = [], None
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, _ in bag.read_messages(["/tf", "/tf_static", DEPTH_TOPIC, INFO_TOPIC]):
            if topic in ("/tf", "/tf_static"):
                add = buf.set_transform_static if topic == "/tf_static" else buf.set_transform
                with warnings.catch_warnings():
                    # rosbag's generated message classes fail tf2's isinstance check; the
                    # fields are the same.
                    warnings.simplefilter("ignore", UserWarning)
                    for t in msg.transforms:
                        add(t, "bag")
            elif topic == INFO_TOPIC:
                k = np.array(msg.K).reshape(3, 3)
            else:
                frames.append(msg)
    if not frames or k is None:
        raise RuntimeError(f"{bag_path}: no depth frames / camera_info on {DEPTH_TOPIC}")
    clouds = []
    for msg in frames:
        depth = np.frombuffer(msg.data, dtype="<u2").reshape(msg.height, msg.width)
        pose = _matrix(buf.lookup_transform_core(
            world_frame, msg.header.frame_id, msg.header.stamp).transform)
        pts = depth_points(depth, k, stride) @ pose[:3, :3].T + pose[:3, 3]
        if crop is not None:
            lo, hi = np.asarray(crop[0]), np.asarray(crop[1])
            pts = pts[np.all((pts >= lo) & (pts <= hi), axis=1)]
        clouds.append(voxel_filter(pts, leaf_m))
    return voxel_filter(np.concatenate(clouds), leaf_m)
