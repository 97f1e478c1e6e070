"""scd_common.atomic_io: the target is either the old or the whole new file, never a temp leak."""
import os
import stat

import pytest

from scd_common import atomic_io
from scd_common.atomic_io import write_atomic


def test_writes_text_and_bytes_readable_by_others(tmp_path):
    path = tmp_path / "out.yaml"
    write_atomic(str(path), "a: 1\n")
    assert path.read_text() == "a: 1\n"
    assert stat.S_IMODE(path.stat().st_mode) == 0o644  # mkstemp alone would leave 0600
    write_atomic(str(path), b"\x00\x01")
    assert path.read_bytes() == b"\x00\x01"
    assert os.listdir(tmp_path) == ["out.yaml"]


def test_failure_keeps_the_old_file_and_removes_the_temporary(tmp_path, monkeypatch):
    path = tmp_path / "out.bin"
    path.write_bytes(b"old")

    def full_disk(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", full_disk)
    with pytest.raises(OSError, match="No space"):
        write_atomic(str(path), b"new data")
    assert path.read_bytes() == b"old"
    assert os.listdir(tmp_path) == ["out.bin"]


def test_the_file_and_its_directory_are_fsynced_before_returning(tmp_path, monkeypatch):
    synced = []
    real_fsync = os.fsync

    def recording_fsync(fd):
        synced.append(stat.S_ISDIR(os.fstat(fd).st_mode))
        real_fsync(fd)

    monkeypatch.setattr(os, "fsync", recording_fsync)
    write_atomic(str(tmp_path / "f"), "x")
    assert synced == [False, True]


def test_exclusive_never_replaces_an_existing_file(tmp_path):
    path = tmp_path / "v1.json"
    write_atomic(str(path), "{}", exclusive=True)
    with pytest.raises(FileExistsError):
        write_atomic(str(path), "{\"other\": 1}", exclusive=True)
    assert path.read_text() == "{}"
    assert os.listdir(tmp_path) == ["v1.json"]


def test_missing_directory_is_an_os_error(tmp_path):
    with pytest.raises(OSError):
        write_atomic(str(tmp_path / "no" / "such" / "dir.txt"), "x")


def test_fsync_directory_refuses_a_missing_directory(tmp_path):
    atomic_io.fsync_directory(str(tmp_path))
    with pytest.raises(OSError):
        atomic_io.fsync_directory(str(tmp_path / "missing"))


def test_a_symlink_keeps_pointing_at_the_new_file(tmp_path):
    (tmp_path / "real.yaml").write_text("old")
    os.symlink("real.yaml", str(tmp_path / "link.yaml"))
    write_atomic(str(tmp_path / "link.yaml"), "new")
    assert os.path.islink(str(tmp_path / "link.yaml"))
    assert (tmp_path / "real.yaml").read_text() == "new"


def test_a_device_is_written_not_replaced():
    write_atomic(os.devnull, "discarded")
    assert stat.S_ISCHR(os.stat(os.devnull).st_mode)
