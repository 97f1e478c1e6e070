"""Reading and writing the shared YAML files with clear errors (ROS-free)."""
import os

import yaml
from scd_common.atomic_io import write_atomic


class FormatError(ValueError):
    """A file or parameter tree does not follow the shared format; the message says where."""


def read_yaml(path: str):
    """Parse the YAML file at ``path``.

    Raises:
        FormatError: the file is missing, unreadable or not valid YAML.
    """
    try:
        with open(path, "r", encoding="utf-8") as stream:
            return yaml.safe_load(stream)
    except OSError as err:
        raise FormatError(f"{path}: cannot read: {err.strerror}") from None
    except yaml.YAMLError as err:
        raise FormatError(f"{path}: not valid YAML: {err}") from None
    except UnicodeDecodeError as err:  # the stream decodes before PyYAML sees it
        raise FormatError(f"{path}: not UTF-8 text: {err}") from None


def write_yaml(path: str, data, header: str = "") -> None:
    """Write ``data`` to ``path`` atomically and durably (a reader, or a reboot, never sees half a
    file; a failed write leaves the old one).

    Raises:
        FormatError: the directory cannot be written.
    """
    directory = os.path.dirname(os.path.abspath(path))
    text = header + yaml.safe_dump(data, default_flow_style=None, sort_keys=False)
    try:
        os.makedirs(directory, exist_ok=True)
        write_atomic(path, text)
    except OSError as err:
        raise FormatError(f"{path}: cannot write: {err.strerror}") from None


def require_mapping(data, where: str) -> dict:
    """Return ``data`` if it is a mapping, else raise FormatError naming ``where``."""
    if not isinstance(data, dict):
        raise FormatError(f"{where}: expected a mapping, got {type(data).__name__}")
    return data


def rounded(vec, digits: int = 4) -> list:
    """A vector as a plain list rounded to 0.1 mm, so saved files stay readable."""
    return [round(float(v), digits) for v in vec]
