"""Write a Scenario to a rosbag with the topic layout of an OpenNI2 camera (the only ROS module).

Topics: /camera/rgb/image_raw (rgb8), /camera/rgb/camera_info, /camera/depth_registered/image_raw
(16UC1, mm), /camera/depth_registered/camera_info, /tf, /tf_static. Registered depth lives in the
RGB optical frame, so both cameras share one frame and one set of intrinsics.
"""
import rosbag
import rospy
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import CameraInfo, Image
from scd_common.rotations import quaternion_from_matrix
from tf2_msgs.msg import TFMessage

TOPICS = {
    "rgb": "/camera/rgb/image_raw",
    "rgb_info": "/camera/rgb/camera_info",
    "depth": "/camera/depth_registered/image_raw",
    "depth_info": "/camera/depth_registered/camera_info",
    "tf": "/tf",
    "tf_static": "/tf_static",
}
# Bag start time [s since epoch]: fixed so that the same seed gives the same bag.
DEFAULT_START_S = 1_700_000_000.0


def _latched_header(topic, msg):
    """Connection header marked latching, as tf2's static broadcaster has: rosbag play then
    re-publishes /tf_static latched, so nodes started after the first message still get it."""
    return {"topic": topic, "type": msg._type, "md5sum": msg._md5sum,
            "message_definition": msg._full_text, "latching": "1", "callerid": "/scenario_sim"}


def transform_msg(parent, child, t, stamp):
    """geometry_msgs/TransformStamped of a 4x4 transform parent <- child."""
    msg = TransformStamped()
    msg.header.stamp, msg.header.frame_id, msg.child_frame_id = stamp, parent, child
    msg.transform.translation.x, msg.transform.translation.y, msg.transform.translation.z = \
        (float(v) for v in t[:3, 3])
    q = quaternion_from_matrix(t[:3, :3])
    r = msg.transform.rotation
    r.x, r.y, r.z, r.w = (float(v) for v in q)
    return msg


def camera_info_msg(cam, frame_id, stamp):
    """sensor_msgs/CameraInfo of a distortion-free pinhole camera."""
    msg = CameraInfo()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    msg.width, msg.height = cam.width_px, cam.height_px
    msg.distortion_model = "plumb_bob"
    msg.D = [0.0] * 5
    msg.K = [cam.fx, 0.0, cam.cx, 0.0, cam.fy, cam.cy, 0.0, 0.0, 1.0]
    msg.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    msg.P = [cam.fx, 0.0, cam.cx, 0.0, 0.0, cam.fy, cam.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    return msg


def image_msg(array, encoding, frame_id, stamp):
    """sensor_msgs/Image of an (H, W) uint16 or (H, W, 3) uint8 array (little endian)."""
    msg = Image()
    msg.header.stamp, msg.header.frame_id = stamp, frame_id
    msg.height, msg.width = array.shape[:2]
    msg.encoding, msg.is_bigendian = encoding, 0
    msg.step = array.strides[0]
    msg.data = array.astype(array.dtype.newbyteorder("<"), copy=False).tobytes()
    return msg


def _tf_message(samples_tf, stamp):
    return TFMessage(transforms=[transform_msg(p, c, t, stamp) for p, c, t in samples_tf])


def robot_topics(robot=""):
    """The bag's topics; a fleet robot's camera topics are under /<robot> (tf stays global)."""
    if not robot:
        return dict(TOPICS)
    return {k: (v if k.startswith("tf") else "/" + robot + v) for k, v in TOPICS.items()}


def write_bag(path, scenario, progress=None, start_s=DEFAULT_START_S, fleet_robot=""):
    """Render every frame of scenario into a bag at path. progress: callable(n) per frame.
    fleet_robot: a fleet robot's id: camera topics under /<robot>, frames <robot>/... (scenario's
    cfg.robot must carry the prefixed frames: RobotFrames.prefixed).

    Returns the number of image frames written. Raises OSError if the bag cannot be written.
    """
    robot, cam = scenario.cfg.robot, scenario.camera
    frame_id = robot.rgb_optical
    static = robot.static_transforms()
    frame_set = set(scenario.frame_indices)
    topics = robot_topics(fleet_robot)
    count = 0
    with rosbag.Bag(path, "w") as bag:
        for k, sample in enumerate(scenario.samples):
            stamp = rospy.Time.from_sec(start_s + sample.t_s)
            if k == 0:
                msg = _tf_message(static, stamp)
                bag.write(topics["tf_static"], msg, stamp,
                          connection_header=_latched_header(topics["tf_static"], msg))
            moving = [(robot.world, robot.base, sample.world_from_base),
                      (robot.arm_base, robot.ee, sample.arm_base_from_ee)]
            bag.write(topics["tf"], _tf_message(moving, stamp), stamp)
            if k not in frame_set:
                continue
            frame = scenario.render(sample)
            for kind, arr, enc in (("rgb", frame.rgb, "rgb8"), ("depth", frame.depth_mm, "16UC1")):
                bag.write(topics[kind], image_msg(arr, enc, frame_id, stamp), stamp)
                bag.write(topics[kind + "_info"], camera_info_msg(cam, frame_id, stamp), stamp)
            count += 1
            if progress is not None:
                progress(1)
    return count
