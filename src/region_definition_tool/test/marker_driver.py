"""Drives an interactive-marker server the way RViz does, for the rostests.

Subscribes to ``<ns>/update_full`` and ``<ns>/update`` to learn markers, poses and menu entries,
and publishes ``visualization_msgs/InteractiveMarkerFeedback`` on ``<ns>/feedback``.
"""
import threading
import time

import rospy
from geometry_msgs.msg import Point, Pose, Quaternion
from scd_common.testing import polling
from scd_msgs.srv import FilePath
from visualization_msgs.msg import InteractiveMarkerFeedback, InteractiveMarkerInit, InteractiveMarkerUpdate

CLIENT_ID = "/rviz_under_test/InteractiveMarkers"
# The server rejects a client's feedback for 1 s after it created a marker (its guard against two
# clients fighting over one marker); a person never clicks that fast, the test must wait it out.
NEW_MARKER_GUARD_S = 1.2


def wait_for(predicate, timeout_s=10.0, what="condition"):
    """``polling.wait_for`` that also gives up when rospy shuts down."""
    return polling.wait_for(predicate, timeout_s, what, stop=rospy.is_shutdown)


def tool_files(ns):
    """A tool node's ``~file`` param and its ``~load`` and ``~save`` FilePath services, once they are up."""
    rospy.wait_for_service(ns + "/load")
    load, save = (rospy.ServiceProxy(ns + op, FilePath) for op in ("/load", "/save"))
    return rospy.get_param(ns + "/file"), load, save


class MarkerDriver:
    def __init__(self, server_ns):
        self.ns = server_ns
        self.markers = {}
        self.first_seen = {}
        self.lock = threading.Lock()
        self.pub = rospy.Publisher(server_ns + "/feedback", InteractiveMarkerFeedback, queue_size=10)
        rospy.Subscriber(server_ns + "/update_full", InteractiveMarkerInit, self._on_init)
        rospy.Subscriber(server_ns + "/update", InteractiveMarkerUpdate, self._on_update)
        wait_for(lambda: self.pub.get_num_connections() > 0, what=f"{server_ns}/feedback subscriber")
        wait_for(lambda: self.markers, what=f"markers from {server_ns}")

    def _on_init(self, msg):
        with self.lock:
            self.markers = {m.name: m for m in msg.markers}
            for name in self.markers:
                self.first_seen.setdefault(name, time.time())

    def _on_update(self, msg):
        with self.lock:
            for marker in msg.markers:
                self.markers[marker.name] = marker
                self.first_seen.setdefault(marker.name, time.time())
            for pose in msg.poses:
                if pose.name in self.markers:
                    self.markers[pose.name].pose = pose.pose
            for name in msg.erases:
                self.markers.pop(name, None)
                self.first_seen.pop(name, None)

    def marker(self, name):
        with self.lock:
            return self.markers.get(name)

    def position(self, name):
        p = self.marker(name).pose.position
        return (p.x, p.y, p.z)

    def menu_id(self, marker_name, title):
        marker = wait_for(lambda: self.marker(marker_name), what=f"marker {marker_name}")
        for entry in marker.menu_entries:
            if entry.title == title:
                return entry.id
        raise AssertionError(f"{marker_name} has no menu entry {title!r}: {[e.title for e in marker.menu_entries]}")

    def _feedback(self, marker_name, event_type, position=None):
        wait_for(lambda: marker_name in self.first_seen, what=f"marker {marker_name}")
        delay = self.first_seen[marker_name] + NEW_MARKER_GUARD_S - time.time()
        if delay > 0:
            time.sleep(delay)
        fb = InteractiveMarkerFeedback(client_id=CLIENT_ID, marker_name=marker_name, event_type=event_type)
        fb.header.frame_id = "world"
        fb.header.stamp = rospy.Time.now()
        if position is None:
            position = self.position(marker_name)
        fb.pose = Pose(position=Point(*position), orientation=Quaternion(0, 0, 0, 1))
        return fb

    def drag(self, marker_name, position):
        """Mouse down, a pose update, mouse up: what RViz sends for one drag."""
        self.pub.publish(self._feedback(marker_name, InteractiveMarkerFeedback.MOUSE_DOWN))
        self.pub.publish(self._feedback(marker_name, InteractiveMarkerFeedback.POSE_UPDATE, position))
        self.pub.publish(self._feedback(marker_name, InteractiveMarkerFeedback.MOUSE_UP, position))

    def select_menu(self, marker_name, title):
        fb = self._feedback(marker_name, InteractiveMarkerFeedback.MENU_SELECT)
        fb.menu_entry_id = self.menu_id(marker_name, title)
        self.pub.publish(fb)
