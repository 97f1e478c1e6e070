"""The searchable-space box file shared by the detector, the octree builder and this tool.

Format (lengths in metres)::

    frame_id: world
    min: [x, y, z]
    max: [x, y, z]     # each > min
"""
from dataclasses import dataclass

from scd_common.boxes import Box, BoxError

from .yaml_io import FormatError, read_yaml, require_mapping, rounded, write_yaml


@dataclass(frozen=True)
class SearchableSpace:
    """The box the detector searches, in ``frame_id``."""

    box: Box
    frame_id: str = "world"

    def to_dict(self) -> dict:
        return {"frame_id": self.frame_id, "min": rounded(self.box.min), "max": rounded(self.box.max)}

    @classmethod
    def from_dict(cls, data, where: str = "searchable space") -> "SearchableSpace":
        """Parse the shared format.

        Raises:
            FormatError: keys missing, vectors malformed, or max not > min.
        """
        data = require_mapping(data, where)
        missing = [k for k in ("min", "max") if k not in data]
        if missing:
            raise FormatError(f"{where}: missing key(s) {missing}; expected frame_id, min, max")
        frame_id = data.get("frame_id", "world")
        if not isinstance(frame_id, str) or not frame_id:
            raise FormatError(f"{where}: frame_id must be a non-empty string, got {frame_id!r}")
        try:
            box = Box(data["min"], data["max"])
        except BoxError as err:
            raise FormatError(f"{where}: {err}") from None
        return cls(box, frame_id)


def load_searchable_space(path: str) -> SearchableSpace:
    """Read a searchable-space YAML file.

    Raises:
        FormatError: unreadable file or invalid content (the message names the file).
    """
    return SearchableSpace.from_dict(read_yaml(path), where=path)


def save_searchable_space(path: str, space: SearchableSpace) -> None:
    """Write ``space`` to ``path`` in the shared format.

    Raises:
        FormatError: the file cannot be written.
    """
    header = "# Searchable space: the box the detector and the octree builder look in [m].\n"
    write_yaml(path, space.to_dict(), header)
