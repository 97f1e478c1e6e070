"""searchable_space_tool node: two corner handles in RViz span the searchable box."""
from dataclasses import dataclass, field
import os
from typing import List

from interactive_markers.interactive_marker_server import InteractiveMarkerServer
from interactive_markers.menu_handler import MenuHandler
import rospy
from scd_common.boxes import Box, BoxError
from scd_common.paths import default_file_dir
from scd_msgs.srv import FilePath
from visualization_msgs.msg import InteractiveMarkerFeedback, MarkerArray


from . import markers
from .node_common import file_service, make_lock, menu_file_action, param_vec3, run_tool_node, synchronized
from .searchable_space import SearchableSpace, load_searchable_space, save_searchable_space
from .yaml_io import FormatError

CORNERS = ("corner_a", "corner_b")


@dataclass
class SearchableToolConfig:
    """Parameters of the searchable-space tool (private params of the same names)."""

    frame_id: str = "world"
    file: str = "searchable_space.yaml"     # default save/load path
    file_dir: str = ""                      # ~save/~load only reach files here; "" = the directory of file
    initial_min_m: List[float] = field(default_factory=lambda: [-1.0, -1.0, 0.0])
    initial_max_m: List[float] = field(default_factory=lambda: [1.0, 1.0, 2.0])
    handle_diameter_m: float = 0.08

    def validate(self) -> None:
        Box(self.initial_min_m, self.initial_max_m)  # raises BoxError
        if not self.handle_diameter_m > 0.0:
            raise ValueError(f"handle_diameter_m must be > 0, got {self.handle_diameter_m}")

    @classmethod
    def from_params(cls) -> "SearchableToolConfig":
        d = cls()
        config = cls(frame_id=rospy.get_param("~frame_id", d.frame_id), file=rospy.get_param("~file", d.file),
                     file_dir=rospy.get_param("~file_dir", d.file_dir),
                     initial_min_m=param_vec3("~initial_min_m", d.initial_min_m),
                     initial_max_m=param_vec3("~initial_max_m", d.initial_max_m),
                     handle_diameter_m=float(rospy.get_param("~handle_diameter_m", d.handle_diameter_m)))
        config.validate()
        return config


class SearchableSpaceTool:
    """Keeps two corner markers and the box between them; saves/loads the shared YAML."""

    def __init__(self, config: SearchableToolConfig):
        self.config = config
        self._lock = make_lock()
        self.frame_id = config.frame_id
        self.corners = {CORNERS[0]: tuple(config.initial_min_m), CORNERS[1]: tuple(config.initial_max_m)}
        self.server = InteractiveMarkerServer(rospy.get_name())
        self.menu = MenuHandler()
        self.menu.insert("Save to file", callback=self._on_save_menu)
        self.menu.insert("Load from file", callback=self._on_load_menu)
        self.box_pub = rospy.Publisher("~box", MarkerArray, queue_size=1, latch=True)
        file_dir = default_file_dir(config.file_dir, config.file)
        rospy.loginfo("searchable_space_tool: ~save/~load confined to %s", file_dir)
        rospy.Service("~save", FilePath,
                      file_service(self.save, lambda: self.config.file, file_dir, "save searchable space"))
        rospy.Service("~load", FilePath,
                      file_service(self.load, lambda: self.config.file, file_dir, "load searchable space"))
        if config.file and os.path.exists(os.path.expanduser(config.file)):
            try:
                rospy.loginfo("searchable_space_tool: %s", self.load(os.path.expanduser(config.file)))
            except FormatError as err:
                rospy.logerr("searchable_space_tool: ignoring %s", err)
        self._rebuild()

    def box(self) -> Box:
        """The current box; raises BoxError if the corners coincide on an axis."""
        return Box.from_corners(*self.corners.values())

    @synchronized
    def save(self, path: str) -> str:
        try:
            space = SearchableSpace(self.box(), self.frame_id)
        except BoxError as err:
            raise FormatError(f"cannot save: {err}") from None
        save_searchable_space(path, space)
        return f"saved min {list(space.box.min)} max {list(space.box.max)} to {path}"

    @synchronized
    def load(self, path: str) -> str:
        space = load_searchable_space(path)
        self.frame_id = space.frame_id
        self.corners = {CORNERS[0]: space.box.min, CORNERS[1]: space.box.max}
        self._rebuild()
        return f"loaded min {list(space.box.min)} max {list(space.box.max)} from {path}"

    def _rebuild(self):
        for name, position in self.corners.items():
            marker = markers.handle_marker(name, self.frame_id, position, self.config.handle_diameter_m,
                                           description="searchable space")
            self.server.insert(marker, self._on_feedback)
            self.menu.apply(self.server, name)
        self.server.applyChanges()
        self._publish_box()

    @synchronized
    def _on_feedback(self, feedback):
        if feedback.event_type != InteractiveMarkerFeedback.POSE_UPDATE:
            return
        if feedback.marker_name in self.corners:
            self.corners[feedback.marker_name] = markers.position_of(feedback.pose)
            self._publish_box()
            self.server.applyChanges()

    def _publish_box(self):
        try:
            box = self.box()
        except BoxError as err:
            rospy.logwarn_throttle(2.0, "searchable_space_tool: %s", err)
            return
        self.box_pub.publish(MarkerArray(markers=[
            markers.box_solid(0, self.frame_id, box, markers.SEARCHABLE_RGBA, ns="searchable_space"),
            markers.box_outline(1, self.frame_id, box, markers.SEARCHABLE_RGBA, ns="searchable_space"),
        ]))

    def _on_save_menu(self, _feedback):
        menu_file_action("searchable_space_tool", self.save, self.config.file, "save")

    def _on_load_menu(self, _feedback):
        menu_file_action("searchable_space_tool", self.load, self.config.file, "load")


def main():
    return run_tool_node("searchable_space_tool", __doc__, SearchableToolConfig.from_params, SearchableSpaceTool)
