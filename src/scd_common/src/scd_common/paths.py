"""Confining caller-given file paths to one directory (the ``~file_dir`` of the file services).

A ROS service can be called by anything on the network that reaches the master, so a path in a
request must not let it read or overwrite files outside the directory the node was configured
for. The C++ twin is ``scd_core/confined_path.h``; both follow the same rules.
"""
import os


class PathError(ValueError):
    """A requested path is refused; the message says why and names the path."""


def confine_path(requested: str, root_dir: str) -> str:
    """The real path that ``requested`` means, if it lies inside ``root_dir``.

    A relative ``requested`` is taken relative to ``root_dir``; an absolute one must lie inside
    it. Symlinks are resolved (also a dangling last component), so a link inside ``root_dir``
    that points out of it is refused. The file itself need not exist (a save creates it).

    Returns the resolved absolute path, which the caller should open (not ``requested``), so
    that what was checked is what is used. A symlink swapped in between the check and the
    open is not caught: the directory must not be writable by those the check keeps out.

    Raises:
        PathError: empty path or root, a NUL byte, a ``..`` component, or a path (after
            resolving symlinks) outside ``root_dir``.
    """
    if not root_dir:
        raise PathError("no directory to confine file paths to (file_dir is empty)")
    if not requested:
        raise PathError("empty file path")
    if "\0" in requested:
        raise PathError("file path %r contains a NUL byte" % requested)
    requested = os.path.expanduser(requested)
    # Refused even when it would resolve inside: a '..' in a request is never needed, and a
    # lexical rule cannot be fooled by a symlinked parent the way '..'-then-check can.
    if ".." in requested.replace(os.sep, "/").split("/"):
        raise PathError("file path %r contains '..'" % requested)
    root = os.path.realpath(os.path.expanduser(root_dir))
    candidate = os.path.realpath(os.path.join(root, requested))  # join keeps an absolute path
    if candidate != root and not candidate.startswith(root.rstrip(os.sep) + os.sep):
        raise PathError("file path %r is outside the allowed directory %s (it resolves to %s)"
                        % (requested, root, candidate))
    if candidate == root:
        raise PathError("file path %r is the allowed directory itself, not a file in it" % requested)
    return candidate


def default_file_dir(file_dir: str, default_file: str) -> str:
    """The directory file services are confined to: ``file_dir`` if set, else the directory of
    the node's default file (absolute, relative to the working directory), so the file a launch
    file configures is always reachable and its siblings are the only others."""
    if file_dir:
        return os.path.abspath(os.path.expanduser(file_dir))
    return os.path.dirname(os.path.abspath(os.path.expanduser(default_file or "x")))
