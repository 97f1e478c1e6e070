"""Content-addressed cache of the expensive artefacts (bags, octrees, detections) in eval/cache/.

A step's key is the SHA-256 of everything that decides its output: the bytes of its input files,
the identity of the tool (the bytes of its executable or sources) and its arguments. A rerun with
the same inputs is a lookup; any change (a rebuilt detector, an edited scene) is a new key.
"""
import hashlib
import json
import os
import shutil
import tempfile

_FILE_HASHES = {}   # (path, size, mtime_ns) -> sha256, so a big bag is read once per run


def file_hash(path):
    """SHA-256 hex digest of a file's bytes (memoised on path, size and mtime)."""
    st = os.stat(path)
    memo = (os.path.abspath(path), st.st_size, st.st_mtime_ns)
    if memo not in _FILE_HASHES:
        h = hashlib.sha256()
        with open(path, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
        _FILE_HASHES[memo] = h.hexdigest()
    return _FILE_HASHES[memo]


def tree_hash(paths):
    """SHA-256 over several files (sorted by path), e.g. a Python package's sources."""
    h = hashlib.sha256()
    for p in sorted(paths):
        h.update(p.encode() + b"\0" + file_hash(p).encode())
    return h.hexdigest()


def key_of(**parts):
    """Cache key: SHA-256 of the JSON of parts (which must be JSON-serialisable)."""
    return hashlib.sha256(json.dumps(parts, sort_keys=True).encode()).hexdigest()[:24]


class Cache:
    """eval/cache/<step>/<key>/ directories; a directory exists only once complete."""

    def __init__(self, root):
        self.root = root
        os.makedirs(root, exist_ok=True)

    def path(self, step, key):
        """Directory of an entry (may not exist)."""
        return os.path.join(self.root, step, key)

    def get(self, step, key):
        """Directory of a complete entry, or None."""
        d = self.path(step, key)
        return d if os.path.isdir(d) else None

    def produce(self, step, key, make):
        """Directory of the entry, calling make(tmp_dir) to fill it when missing.

        make writes its files into tmp_dir; the directory is renamed into place only if make
        returns without raising, so an interrupted run never leaves a half entry behind.
        """
        done = self.get(step, key)
        if done:
            return done
        os.makedirs(os.path.join(self.root, step), exist_ok=True)
        tmp = tempfile.mkdtemp(prefix=f".{key}.", dir=os.path.join(self.root, step))
        try:
            make(tmp)
            os.rename(tmp, self.path(step, key))
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        return self.path(step, key)
