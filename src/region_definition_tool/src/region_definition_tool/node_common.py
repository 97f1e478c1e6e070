"""rospy glue shared by the tool nodes: params, file services, locking."""
import functools
import threading

import rospy
from scd_common.paths import confine_path
from scd_msgs.srv import FilePathResponse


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
