"""The journal when the disk refuses: a full disk mid-line, a read-only folder for the versions.
The error reaches the caller, the journal stays parseable and its sequence gap-free."""

import os
import resource
import shutil
import signal
import stat
import tempfile

import pytest

from wm_json_bridge.journal import Journal, read_journal
from wm_json_bridge.model import WorldModel
from wm_json_bridge.versions import write_version

NOBODY = 65534


def in_child(body):
    """Runs ``body()`` in a forked child (limits and uids must not leak into pytest); returns
    what it returned (a short str), or raises AssertionError with the child's failure."""
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(read_fd)
        try:
            out, code = body().encode(), 0
        except BaseException as e:  # noqa: B902 - everything must reach the parent
            out, code = ("%s: %s" % (type(e).__name__, e)).encode(), 1
        os.write(write_fd, out)
        os._exit(code)
    os.close(write_fd)
    with os.fdopen(read_fd, "rb") as f:
        text = f.read().decode()
    _, status = os.waitpid(pid, 0)
    assert os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0, text
    return text


def limit_file_size(size_bytes):
    # A file-size limit stops a write in the middle as a full disk does (EFBIG for ENOSPC);
    # Python ignores SIGXFSZ, but say so: the default would kill the child instead.
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (size_bytes, size_bytes))


def test_a_full_disk_mid_line_leaves_the_journal_as_it_was(tmp_path):
    path = str(tmp_path / "j.jsonl")
    j = Journal(path)
    j.append([{"type": "t", "i": i} for i in range(2)])
    j.close()
    good = os.path.getsize(path)

    def child():
        journal = Journal(path)
        limit_file_size(good + 200)
        with pytest.raises(OSError, match="too large"):
            journal.append([{"type": "big", "text": "x" * 1000}])  # a part of it fits
        assert journal.next_seq == 3
        journal.append([{"type": "small"}])  # room again (the disk was cleaned): seq 3 follows 2
        journal.close()
        return "ok"

    assert in_child(child) == "ok"
    result = read_journal(path)  # the old code left half a line before seq 3: JournalError
    assert [r["seq"] for r in result.records] == [1, 2, 3]
    assert result.records[-1]["type"] == "small"
    assert result.torn_tail == b""


def test_a_new_journal_is_readable_by_the_group_only(tmp_path):
    path = tmp_path / "j.jsonl"
    Journal(str(path)).close()
    assert stat.S_IMODE(path.stat().st_mode) == 0o640


@pytest.fixture
def open_dir():
    """A directory others can reach (pytest's tmp_path is 0700 to other users)."""
    path = tempfile.mkdtemp(prefix="wm_faults_")
    os.chmod(path, 0o755)
    yield path
    shutil.rmtree(path)


def test_a_read_only_versions_folder_gives_a_clear_error_and_keeps_the_old_versions(open_dir, tiny):
    folder = os.path.join(open_dir, "models")
    model = WorldModel.from_dict(tiny)
    old = write_version(model, folder, "wm")
    if os.geteuid() == 0:  # root ignores the folder's mode: the writer below runs as nobody
        os.chown(folder, NOBODY, NOBODY)
    model.version += 1

    def writer(expect_error):
        def body():
            if os.geteuid() == 0:
                os.setgid(NOBODY)
                os.setuid(NOBODY)
            if not expect_error:
                return write_version(model, folder, "wm")
            with pytest.raises(PermissionError, match="Permission denied"):
                write_version(model, folder, "wm")
            return "refused"
        return body

    os.chmod(folder, 0o555)
    assert in_child(writer(True)) == "refused"
    assert os.listdir(folder) == [os.path.basename(old)]
    assert WorldModel.load(old).version == model.version - 1
    os.chmod(folder, 0o755)  # the same writer succeeds once the folder is writable
    assert os.path.isfile(in_child(writer(False)))
