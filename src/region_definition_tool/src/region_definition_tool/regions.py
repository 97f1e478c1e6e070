"""Free/occupied regions in the shared, rosparam-compatible format (ROS-free).

File and parameter tree (``rosparam load regions.yaml /regions`` gives the same params)::

    frame_id: world
    regions:
      <region_id>:                 # [a-zA-Z0-9_]+
        name: "rack R1 level 2"
        center: [x, y, z]          # [m]
        size: [sx, sy, sz]         # [m], each > 0
        state: free                # or: occupied
"""
from dataclasses import dataclass, replace
import re
from typing import Dict, Optional

from scd_common.boxes import Box, BoxError

from .yaml_io import FormatError, read_yaml, require_mapping, rounded, write_yaml

FREE = "free"
OCCUPIED = "occupied"
STATES = (FREE, OCCUPIED)
_ID_PATTERN = re.compile(r"^[A-Za-z0-9_]+$")


@dataclass(frozen=True)
class Region:
    """One box that the model says is free or occupied."""

    region_id: str
    box: Box
    state: str = FREE
    name: str = ""

    def __post_init__(self):
        if not _ID_PATTERN.match(self.region_id):
            raise FormatError(f"region id {self.region_id!r} must match [a-zA-Z0-9_]+")
        if self.state not in STATES:
            raise FormatError(f"region {self.region_id}: state must be one of {STATES}, got {self.state!r}")

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "center": rounded(self.box.center),
            "size": rounded(self.box.size),
            "state": self.state,
        }

    @classmethod
    def from_dict(cls, region_id: str, data, where: str) -> "Region":
        """Parse one entry of ``regions``.

        Raises:
            FormatError: keys missing or malformed (the message names the region).
        """
        where = f"{where}: region {region_id}"
        data = require_mapping(data, where)
        missing = [k for k in ("center", "size", "state") if k not in data]
        if missing:
            raise FormatError(f"{where}: missing key(s) {missing}")
        try:
            box = Box.from_center_size(data["center"], data["size"])
        except BoxError as err:
            raise FormatError(f"{where}: {err}") from None
        name = data.get("name", "")
        if not isinstance(name, str):
            name = str(name)
        return cls(str(region_id), box, str(data["state"]), name)


class RegionSet:
    """An ordered collection of regions with unique ids, in one frame."""

    def __init__(self, frame_id: str = "world"):
        self.frame_id = frame_id
        self._regions: Dict[str, Region] = {}

    def __len__(self):
        return len(self._regions)

    def __iter__(self):
        return iter(list(self._regions.values()))

    def __contains__(self, region_id):
        return region_id in self._regions

    def get(self, region_id: str) -> Region:
        """The region with ``region_id``; raises KeyError if there is none."""
        return self._regions[region_id]

    def put(self, region: Region) -> None:
        """Insert or replace a region (keyed by its id)."""
        self._regions[region.region_id] = region

    def remove(self, region_id: str) -> None:
        """Delete a region; raises KeyError if there is none."""
        del self._regions[region_id]

    def new_id(self, prefix: str = "region") -> str:
        """The first ``<prefix>_<n>`` (n = 1, 2, ...) not used yet."""
        n = 1
        while f"{prefix}_{n}" in self._regions:
            n += 1
        return f"{prefix}_{n}"

    def add(self, box: Box, state: str = FREE, name: Optional[str] = None) -> Region:
        """Add a new region with a fresh id; its name defaults to the id."""
        region_id = self.new_id()
        region = Region(region_id, box, state, name if name is not None else region_id)
        self.put(region)
        return region

    def duplicate(self, region_id: str) -> Region:
        """Copy a region, shifted by its own length along x so the copy sits beside it.

        Raises:
            KeyError: no region has ``region_id``.
        """
        src = self.get(region_id)
        copy_id = self.new_id()
        box = src.box.translated((src.box.size[0], 0.0, 0.0))
        copy = replace(src, region_id=copy_id, box=box, name=f"{src.name} (copy)")
        self.put(copy)
        return copy

    def to_dict(self) -> dict:
        """The shared format as plain Python (what goes into the param server or a file)."""
        return {"frame_id": self.frame_id, "regions": {r.region_id: r.to_dict() for r in self}}

    @classmethod
    def from_dict(cls, data, where: str = "regions") -> "RegionSet":
        """Parse the shared format; a missing or empty ``regions`` key is an empty set.

        Raises:
            FormatError: malformed content (the message names the offending region).
        """
        data = require_mapping(data, where)
        frame_id = data.get("frame_id", "world")
        if not isinstance(frame_id, str) or not frame_id:
            raise FormatError(f"{where}: frame_id must be a non-empty string, got {frame_id!r}")
        entries = data.get("regions") or {}
        entries = require_mapping(entries, f"{where}: regions")
        result = cls(frame_id)
        for region_id, entry in entries.items():
            result.put(Region.from_dict(str(region_id), entry, where))
        return result


def load_regions(path: str) -> RegionSet:
    """Read a regions YAML file.

    Raises:
        FormatError: unreadable file or invalid content (the message names file and region).
    """
    return RegionSet.from_dict(read_yaml(path), where=path)


def save_regions(path: str, regions: RegionSet) -> None:
    """Write ``regions`` to ``path`` (loadable with ``rosparam load <path> /regions``).

    Raises:
        FormatError: the file cannot be written.
    """
    header = "# Regions for the detector's mode 2; load with: rosparam load <this file> /regions\n"
    write_yaml(path, regions.to_dict(), header)
