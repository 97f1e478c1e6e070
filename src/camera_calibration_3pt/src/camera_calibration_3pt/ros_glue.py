"""rospy helpers shared by the calibration nodes: tf lookups and point markers."""
import rospy
import tf2_ros
from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from .solver import Pose


def pose_of(transform_stamped) -> Pose:
    t, q = transform_stamped.transform.translation, transform_stamped.transform.rotation
    return Pose((t.x, t.y, t.z), (q.x, q.y, q.z, q.w))


def lookup_pose(buffer: tf2_ros.Buffer, parent: str, child: str, stamp, timeout_s: float) -> Pose:
    """T_parent_child at ``stamp`` (rospy.Time(0): latest), waiting up to ``timeout_s``.

    Raises:
        tf2_ros.TransformException: not available in time (the message says why).
    """
    return pose_of(buffer.lookup_transform(parent, child, stamp, rospy.Duration(timeout_s)))


def point_markers(frame_id, points, rgba, ns) -> MarkerArray:
    """Numbered spheres at ``points`` [m], so the user sees what was recorded."""
    array = MarkerArray(markers=[Marker(action=Marker.DELETEALL)])
    for i, p in enumerate(points):
        for kind, z, scale in ((Marker.SPHERE, 0.0, 0.02), (Marker.TEXT_VIEW_FACING, 0.04, 0.04)):
            m = Marker(type=kind, ns=ns, id=2 * i + (kind == Marker.TEXT_VIEW_FACING), action=Marker.ADD)
            m.header.frame_id = frame_id
            m.pose.position = Point(p[0], p[1], p[2] + z)
            m.pose.orientation.w = 1.0
            m.scale.x = m.scale.y = m.scale.z = scale
            m.color = ColorRGBA(*rgba)
            m.text = str(i + 1)
            array.markers.append(m)
    return array
