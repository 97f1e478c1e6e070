"""Builders for the interactive markers and plain markers the tools show (no rospy)."""
import math

from geometry_msgs.msg import Point, Pose, Quaternion, Vector3
from scd_common.boxes import Box
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import InteractiveMarker, InteractiveMarkerControl, Marker

from .regions import FREE

#: RGBA of region boxes: free green, occupied red (the dissertation's Fig. 26 colours).
FREE_RGBA = (0.1, 0.9, 0.1, 0.45)
OCCUPIED_RGBA = (0.95, 0.1, 0.1, 0.45)
SEARCHABLE_RGBA = (0.2, 0.4, 1.0, 0.25)
HANDLE_RGBA = (1.0, 0.85, 0.0, 1.0)

_SQRT_HALF = math.sqrt(0.5)
# Control orientations of the x/y/z arrows, as in the interactive_markers basic_controls tutorial.
_AXES = {"x": (_SQRT_HALF, 0.0, 0.0, _SQRT_HALF), "y": (0.0, 0.0, _SQRT_HALF, _SQRT_HALF),
         "z": (0.0, _SQRT_HALF, 0.0, _SQRT_HALF)}


def pose_at(position) -> Pose:
    return Pose(position=Point(*position), orientation=Quaternion(0.0, 0.0, 0.0, 1.0))


def position_of(pose: Pose):
    return (pose.position.x, pose.position.y, pose.position.z)


def color(rgba) -> ColorRGBA:
    return ColorRGBA(*rgba)


def state_rgba(state: str):
    return FREE_RGBA if state == FREE else OCCUPIED_RGBA


def move_arrow_controls():
    """Three MOVE_AXIS controls (six arrows) along x, y and z."""
    controls = []
    for axis, (x, y, z, w) in _AXES.items():
        control = InteractiveMarkerControl(name=f"move_{axis}", interaction_mode=InteractiveMarkerControl.MOVE_AXIS)
        control.orientation = Quaternion(x, y, z, w)
        controls.append(control)
    return controls


def cube(size, rgba) -> Marker:
    return Marker(type=Marker.CUBE, scale=_vec3(size), color=color(rgba), pose=pose_at((0, 0, 0)))


def sphere(diameter_m, rgba) -> Marker:
    return Marker(type=Marker.SPHERE, scale=_vec3((diameter_m,) * 3), color=color(rgba), pose=pose_at((0, 0, 0)))


def label(text, height_m, z_m) -> Marker:
    return Marker(type=Marker.TEXT_VIEW_FACING, text=text, scale=_vec3((0, 0, height_m)),
                  color=color((1, 1, 1, 1)), pose=pose_at((0, 0, z_m)))


def handle_marker(name, frame_id, position, diameter_m, description="") -> InteractiveMarker:
    """A sphere with x/y/z arrows; right-click shows the menu applied to it."""
    marker = InteractiveMarker(name=name, description=description, scale=max(3 * diameter_m, 0.15))
    marker.header.frame_id = frame_id
    marker.pose = pose_at(position)
    visual = InteractiveMarkerControl(name="handle", interaction_mode=InteractiveMarkerControl.MENU,
                                      always_visible=True)
    visual.markers.append(sphere(diameter_m, HANDLE_RGBA))
    marker.controls.append(visual)
    marker.controls.extend(move_arrow_controls())
    return marker


def region_center_marker(name, frame_id, box: Box, state: str, text: str, scale_m) -> InteractiveMarker:
    """The region's box (green/red) with move arrows at its centre; clicking it opens the menu."""
    marker = InteractiveMarker(name=name, description="", scale=scale_m)
    marker.header.frame_id = frame_id
    marker.pose = pose_at(box.center)
    body = InteractiveMarkerControl(name="box", interaction_mode=InteractiveMarkerControl.MENU,
                                    always_visible=True)
    body.markers.append(cube(box.size, state_rgba(state)))
    body.markers.append(label(text, 0.08, box.size[2] / 2.0 + 0.08))
    marker.controls.append(body)
    marker.controls.extend(move_arrow_controls())
    return marker


def box_outline(marker_id, frame_id, box: Box, rgba, ns="box") -> Marker:
    """The 12 edges of ``box`` as a LINE_LIST."""
    lo, hi = box.min, box.max
    corners = [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    edges = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]
    marker = Marker(type=Marker.LINE_LIST, ns=ns, id=marker_id, action=Marker.ADD, pose=pose_at((0, 0, 0)))
    marker.header.frame_id = frame_id
    marker.scale.x = 0.01
    marker.color = color((rgba[0], rgba[1], rgba[2], 1.0))
    for a, b in edges:
        marker.points.extend([Point(*corners[a]), Point(*corners[b])])
    return marker


def box_solid(marker_id, frame_id, box: Box, rgba, ns="box") -> Marker:
    """``box`` as a translucent CUBE marker."""
    marker = cube(box.size, rgba)
    marker.ns, marker.id, marker.action = ns, marker_id, Marker.ADD
    marker.header.frame_id = frame_id
    marker.pose = pose_at(box.center)
    return marker


def _vec3(values):
    return Vector3(*[float(v) for v in values])
