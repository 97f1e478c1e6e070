"""rospy glue shared by the tool nodes: params, file services, locking."""
import functools
import os
import threading

import rospy
from scd_common.node_help import exit_if_help
from scd_common.paths import confine_path
from scd_msgs.srv import FilePathResponse

from .yaml_io import FormatError


def param_vec3(name, default):
    """A private list-of-3 param, with a clear error on a bad value."""
    value = rospy.get_param(name, default)
    if not isinstance(value, (list, tuple)) or len(value) != 3:
        raise ValueError(f"param {rospy.resolve_name(name)} must be a list of 3 numbers, got {value!r}")
    return [float(v) for v in value]


def resolve_path(requested: str, default: str, file_dir: str) -> str:
    """The file a save/load request means: the given path, else the ``~file`` default, confined
    to ``file_dir`` (a caller must not read or overwrite files elsewhere).

    Raises:
        PathError (a ValueError): the path is empty, has '..', or leads out of ``file_dir``.
    """
    path = requested or default
    if not path:
        raise ValueError("no path given and the ~file param is empty")
    return confine_path(path, file_dir)


def file_service(action, default_path_getter, file_dir, what):
    """Wrap ``action(path) -> message`` as a FilePath service handler that never raises; paths
    are confined to ``file_dir``."""
    def handler(request):
        try:
            path = resolve_path(request.path, default_path_getter(), file_dir)
            message = action(path)
            rospy.loginfo("%s: %s", what, message)
            return FilePathResponse(success=True, message=message)
        except ValueError as err:  # FormatError and PathError are ValueErrors
            rospy.logerr("%s failed: %s", what, err)
            return FilePathResponse(success=False, message=str(err))
    return handler


def synchronized(method):
    """Run a method under the instance's ``_lock``: feedback, menus and services arrive on
    different rospy threads and must not interleave their edits."""
    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        with self._lock:
            return method(self, *args, **kwargs)
    return wrapper


def make_lock():
    return threading.RLock()


def menu_file_action(node, action, path, what):
    """Run ``action(path) -> message`` for a menu entry, which has no caller to answer: the message
    or the FormatError goes to the log."""
    try:
        rospy.loginfo("%s: %s", node, action(os.path.expanduser(path)))
    except FormatError as err:
        rospy.logerr("%s: %s failed: %s", node, what, err)


def run_tool_node(node, summary, config_from_params, make_tool):
    """A tool node's main: ``--help``, init, the config from params (a bad one ends the node with 1
    and a logged reason), the tool, spin. Returns the exit code."""
    exit_if_help("region_definition_tool", node, summary)
    rospy.init_node(node)
    try:
        config = config_from_params()
    except ValueError as err:  # BoxError and FormatError are ValueErrors
        rospy.logfatal("%s: bad parameters: %s", node, err)
        return 1
    rospy.loginfo("%s: %s", node, config)
    tool = make_tool(config)  # noqa: F841 - held while rospy's callbacks use it
    rospy.spin()
    return 0
