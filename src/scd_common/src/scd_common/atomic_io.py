"""Atomic, durable file writes: a reader (or a reboot) sees the old file or the whole new one.

The data go to a temporary file in the target's directory (a rename is atomic only within one
file system), which is fsynced, renamed over the target, and the directory fsynced so the rename
itself survives a power cut. On any error the temporary file is removed and the target is left
as it was.
"""
import os
import tempfile
from typing import Union

#: Permissions of a written file. mkstemp creates 0600; shared outputs (calibrations, regions,
#: octrees) must stay readable by the other users and nodes that load them.
DEFAULT_MODE = 0o644


def write_atomic(path: str, data: Union[bytes, str], exclusive: bool = False,
                 mode: int = DEFAULT_MODE) -> None:
    """Write ``data`` (str is written as UTF-8) to ``path`` atomically and durably.

    With ``exclusive`` an existing ``path`` is never replaced, even by a writer racing this one
    (the new file is hard-linked into place, which fails if the name exists). A symlink's target
    is replaced; a device or pipe is written as it is (it cannot be replaced).

    Raises:
        FileExistsError: ``exclusive`` and ``path`` exists.
        OSError: the directory cannot be written, or the disk is full.
    """
    if isinstance(data, str):
        data = data.encode("utf-8")
    # Through a symlink the file it points to is replaced, not the link.
    path = os.path.realpath(path)
    if not exclusive and os.path.exists(path) and not os.path.isfile(path):
        # A device or pipe (/dev/null, /dev/stdout, a fifo) can only be written, not replaced.
        with open(path, "wb") as stream:
            stream.write(data)
        return
    directory = os.path.dirname(path)
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp", dir=directory)
    try:
        with os.fdopen(fd, "wb") as stream:
            stream.write(data)
            stream.flush()
            os.fchmod(stream.fileno(), mode)
            os.fsync(stream.fileno())
        if exclusive:
            os.link(tmp, path)
            os.unlink(tmp)
        else:
            os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    fsync_directory(directory)


def fsync_directory(directory: str) -> None:
    """Make the creation, rename or removal of entries in ``directory`` durable.

    Raises:
        OSError: the directory cannot be opened.
    """
    fd = os.open(directory or ".", os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
