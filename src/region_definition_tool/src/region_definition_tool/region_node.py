"""region_tool node: free/occupied boxes edited in RViz, mirrored to ROS params and YAML.

Every change is written to the param namespace at once (the detector re-reads it while running)
and sent to RViz with ``applyChanges()``.
"""
from dataclasses import dataclass, field, replace
import os
from typing import List

from interactive_markers.interactive_marker_server import InteractiveMarkerServer
from interactive_markers.menu_handler import MenuHandler
import rospy
from scd_common.boxes import Box
from scd_common.paths import default_file_dir
from scd_msgs.srv import FilePath
from visualization_msgs.msg import InteractiveMarkerFeedback


from . import markers
from .node_common import file_service, make_lock, menu_file_action, param_vec3, run_tool_node, synchronized
from .regions import FREE, OCCUPIED, RegionSet, load_regions, save_regions
from .yaml_io import FormatError

TOOL_MARKER = "region_tool"
CENTER_PREFIX = "center:"
CORNER_PREFIX = "corner:"


@dataclass
class RegionToolConfig:
    """Parameters of the region tool (private params of the same names)."""

    frame_id: str = "world"
    regions_namespace: str = "/regions"   # where the detector reads the regions
    file: str = "regions.yaml"            # default save/load path
    file_dir: str = ""                    # ~save/~load only reach files here; "" = the directory of file
    default_size_m: List[float] = field(default_factory=lambda: [0.6, 0.4, 0.3])
    tool_position_m: List[float] = field(default_factory=lambda: [0.0, 0.0, 1.0])
    min_size_m: float = 0.01              # the corner handle cannot shrink an edge below this
    handle_scale_m: float = 0.3           # arrow length of the handles

    def validate(self) -> None:
        Box.from_center_size((0, 0, 0), self.default_size_m)  # raises BoxError on size <= 0
        if not self.min_size_m > 0.0 or not self.handle_scale_m > 0.0:
            raise ValueError("min_size_m and handle_scale_m must be > 0")
        if not self.regions_namespace:
            raise ValueError("regions_namespace must not be empty")

    @classmethod
    def from_params(cls) -> "RegionToolConfig":
        d = cls()
        config = cls(frame_id=rospy.get_param("~frame_id", d.frame_id),
                     regions_namespace=rospy.resolve_name(rospy.get_param("~regions_namespace", d.regions_namespace)),
                     file=rospy.get_param("~file", d.file),
                     file_dir=rospy.get_param("~file_dir", d.file_dir),
                     default_size_m=param_vec3("~default_size_m", d.default_size_m),
                     tool_position_m=param_vec3("~tool_position_m", d.tool_position_m),
                     min_size_m=float(rospy.get_param("~min_size_m", d.min_size_m)),
                     handle_scale_m=float(rospy.get_param("~handle_scale_m", d.handle_scale_m)))
        config.validate()
        return config


class RegionTool:
    """Interactive markers for a RegionSet; keeps params, file and RViz in step."""

    def __init__(self, config: RegionToolConfig):
        self.config = config
        self._lock = make_lock()
        self.regions = RegionSet(config.frame_id)
        self.server = InteractiveMarkerServer(rospy.get_name())
        self.region_menu = self._make_menu(per_region=True)
        self.tool_menu = self._make_menu(per_region=False)
        file_dir = default_file_dir(config.file_dir, config.file)
        rospy.loginfo("region_tool: ~save/~load confined to %s", file_dir)
        rospy.Service("~save", FilePath, file_service(self.save, lambda: self.config.file, file_dir, "save regions"))
        rospy.Service("~load", FilePath, file_service(self.load, lambda: self.config.file, file_dir, "load regions"))
        self._initial_load()
        self._insert_tool_marker()
        self._commit()

    # --- menus -----------------------------------------------------------------------------
    def _make_menu(self, per_region: bool) -> MenuHandler:
        menu = MenuHandler()
        if per_region:
            menu.insert("Mark free", callback=lambda fb: self._set_state(fb, FREE))
            menu.insert("Mark occupied", callback=lambda fb: self._set_state(fb, OCCUPIED))
            menu.insert("Duplicate", callback=self._on_duplicate)
            menu.insert("Delete", callback=self._on_delete)
        menu.insert("Add region", callback=self._on_add)
        menu.insert("Save to file", callback=lambda fb: self._menu_file(self.save, "save"))
        menu.insert("Load from file", callback=lambda fb: self._menu_file(self.load, "load"))
        return menu

    @synchronized
    def _set_state(self, feedback, state):
        region_id = self._region_of(feedback.marker_name)
        if region_id is None:
            return
        self.regions.put(replace(self.regions.get(region_id), state=state))
        self._insert_region(region_id)
        self._commit()

    @synchronized
    def _on_add(self, feedback):
        size = self.config.default_size_m
        if self._region_of(feedback.marker_name) is None:
            center = markers.position_of(feedback.pose)
            center = (center[0], center[1], center[2] - size[2] - 0.1)  # just under the tool handle
        else:
            src = self.regions.get(self._region_of(feedback.marker_name)).box
            center = (src.center[0], src.center[1] + (src.size[1] + size[1]) / 2.0 + 0.05, src.center[2])
        region = self.regions.add(Box.from_center_size(center, size))
        self._insert_region(region.region_id)
        self._commit()

    @synchronized
    def _on_duplicate(self, feedback):
        region_id = self._region_of(feedback.marker_name)
        if region_id is not None:
            self._insert_region(self.regions.duplicate(region_id).region_id)
            self._commit()

    @synchronized
    def _on_delete(self, feedback):
        region_id = self._region_of(feedback.marker_name)
        if region_id is not None:
            self.regions.remove(region_id)
            self.server.erase(CENTER_PREFIX + region_id)
            self.server.erase(CORNER_PREFIX + region_id)
            self._commit()

    def _menu_file(self, action, what):
        menu_file_action("region_tool", action, self.config.file, what)

    # --- dragging --------------------------------------------------------------------------
    @synchronized
    def _on_center_feedback(self, feedback):
        region_id = self._region_of(feedback.marker_name)
        if feedback.event_type != InteractiveMarkerFeedback.POSE_UPDATE or region_id is None:
            return
        region = self.regions.get(region_id)
        box = region.box.moved_to(markers.position_of(feedback.pose))
        self.regions.put(replace(region, box=box))
        self.server.setPose(CORNER_PREFIX + region_id, markers.pose_at(box.max))
        self._commit()

    @synchronized
    def _on_corner_feedback(self, feedback):
        region_id = self._region_of(feedback.marker_name)
        if feedback.event_type != InteractiveMarkerFeedback.POSE_UPDATE or region_id is None:
            return
        region = self.regions.get(region_id)
        dragged = markers.position_of(feedback.pose)
        box = region.box.scaled_to_corner(dragged, self.config.min_size_m)
        self.regions.put(replace(region, box=box))
        self._insert_region(region_id, corner=box.max != dragged)
        self._commit()

    # --- files -----------------------------------------------------------------------------
    @synchronized
    def save(self, path: str) -> str:
        save_regions(path, self.regions)
        return f"saved {len(self.regions)} region(s) to {path}"

    @synchronized
    def load(self, path: str) -> str:
        """Replace all regions with the file's (a bad file changes nothing)."""
        loaded = load_regions(path)
        self._replace_all(loaded)
        return f"loaded {len(loaded)} region(s) from {path}"

    def _initial_load(self):
        ns = self.config.regions_namespace
        try:
            if rospy.has_param(ns):
                self._replace_all(RegionSet.from_dict(rospy.get_param(ns), where=f"param {ns}"), commit=False)
                rospy.loginfo("region_tool: editing %d region(s) found under %s", len(self.regions), ns)
            elif self.config.file and os.path.exists(os.path.expanduser(self.config.file)):
                rospy.loginfo("region_tool: %s", self.load(os.path.expanduser(self.config.file)))
        except FormatError as err:
            rospy.logerr("region_tool: starting empty: %s", err)

    def _replace_all(self, loaded: RegionSet, commit=True):
        for region in self.regions:
            self.server.erase(CENTER_PREFIX + region.region_id)
            self.server.erase(CORNER_PREFIX + region.region_id)
        self.regions = loaded
        for region in loaded:
            self._insert_region(region.region_id)
        if commit:
            self._commit()

    # --- markers and params ----------------------------------------------------------------
    def _insert_region(self, region_id, corner=True):
        region = self.regions.get(region_id)
        frame = self.regions.frame_id
        name = CENTER_PREFIX + region_id
        center = markers.region_center_marker(name, frame, region.box, region.state,
                                              f"{region.name} ({region.state})", self.config.handle_scale_m)
        self.server.insert(center, self._on_center_feedback)
        self.region_menu.apply(self.server, name)
        if corner:
            name = CORNER_PREFIX + region_id
            handle = markers.handle_marker(name, frame, region.box.max, 0.05, description="")
            handle.scale = self.config.handle_scale_m * 0.6
            self.server.insert(handle, self._on_corner_feedback)
            self.region_menu.apply(self.server, name)

    def _insert_tool_marker(self):
        marker = markers.handle_marker(TOOL_MARKER, self.regions.frame_id, self.config.tool_position_m, 0.1,
                                       description="region tool: right-click to add / save / load")
        self.server.insert(marker, lambda fb: None)
        self.tool_menu.apply(self.server, TOOL_MARKER)

    def _commit(self):
        """Publish the regions as params and push marker changes to RViz."""
        rospy.set_param(self.config.regions_namespace, self.regions.to_dict())
        self.server.applyChanges()

    def _region_of(self, marker_name):
        """The id of the (existing) region a marker belongs to, else None."""
        for prefix in (CENTER_PREFIX, CORNER_PREFIX):
            if marker_name.startswith(prefix) and marker_name[len(prefix):] in self.regions:
                return marker_name[len(prefix):]
        return None


def main():
    return run_tool_node("region_tool", __doc__, RegionToolConfig.from_params, RegionTool)
