"""Durable, ordered journal of World Model update documents (JSON Lines).

One JSON object per line, each with an integer ``seq`` one greater than the line before it,
starting at 1. ``append()`` writes whole lines and fsyncs before returning, so a document the
caller then publishes is on disk. A crash can only leave one incomplete *last* line (a torn write);
``Journal`` detects it on open, moves its bytes to ``<path>.torn`` (kept for inspection) and
truncates the journal to the last complete line, so the sequence continues from the last
complete document. ``read_journal()`` skips such a torn last line too, so a reader never breaks on
a journal whose writer crashed. A malformed line that is *not* last is real corruption and raises.
"""

import json
import os
from dataclasses import dataclass

from scd_common.atomic_io import fsync_directory

#: Mode of a new journal (and of World Model version files): owner writes, group reads.
JOURNAL_MODE = 0o640


class JournalError(ValueError):
    """The journal is corrupt somewhere other than a torn last line (message names the line)."""


@dataclass
class ReadResult:
    records: list
    #: Bytes of an incomplete or unparseable last line (b"" when the journal ends cleanly).
    torn_tail: bytes
    #: Byte offset where the complete lines end.
    good_size: int


def read_journal(path):
    """Reads every complete record of a journal. A missing file reads as empty.

    Raises JournalError for a malformed line before the last one or a broken sequence.
    """
    try:
        with open(path, "rb") as f:
            data = f.read()
    except FileNotFoundError:
        return ReadResult([], b"", 0)
    return _parse(data, path)


def _parse(data, path):
    lines = data.split(b"\n")
    complete, tail = lines[:-1], lines[-1]  # tail: bytes after the last newline (b"" if clean)
    records, offset = [], 0
    for index, raw in enumerate(complete):
        rec = _decode(raw)
        if rec is None:
            if index == len(complete) - 1 and tail == b"":
                # A complete-looking but garbled last line (a block-level torn write can leave
                # zeros): treated as torn like a line without its newline.
                return ReadResult(records, raw, offset)
            raise JournalError("%s line %d: not a valid journal record" % (path, index + 1))
        if records and rec["seq"] != records[-1]["seq"] + 1:
            raise JournalError(
                "%s line %d: seq %r follows %r" % (path, index + 1, rec["seq"], records[-1]["seq"])
            )
        records.append(rec)
        offset += len(raw) + 1
    # A line without its newline was cut mid-write; its writer never got past fsync, so the
    # document was never published and can be dropped.
    return ReadResult(records, tail, offset)


def _decode(raw):
    try:
        rec = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError):
        return None
    if not isinstance(rec, dict) or not isinstance(rec.get("seq"), int):
        return None
    return rec


class Journal:
    """Append-only journal file. Not thread-safe: one writer process per file.

    Opening repairs a torn last line (see module docstring); ``repaired`` tells whether it did.
    Raises JournalError when the file is corrupt before its last line, OSError on I/O errors.
    """

    def __init__(self, path):
        self.path = os.path.abspath(os.path.expanduser(path))
        os.makedirs(os.path.dirname(self.path), exist_ok=True)
        result = read_journal(self.path)
        self.repaired = bool(result.torn_tail)
        if self.repaired:
            self._quarantine(result.torn_tail, result.good_size)
        self.records = result.records
        self.next_seq = result.records[-1]["seq"] + 1 if result.records else 1
        created = not os.path.exists(self.path)
        # 0640: the journal says what the robots saw; the group (planners) reads, others do not.
        self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, JOURNAL_MODE)
        if created:
            fsync_directory(os.path.dirname(self.path))

    def _quarantine(self, tail, good_size):
        with open(self.path + ".torn", "ab") as f:
            f.write(tail + b"\n")
            f.flush()
            os.fsync(f.fileno())
        with open(self.path, "r+b") as f:
            f.truncate(good_size)
            f.flush()
            os.fsync(f.fileno())

    def append(self, docs):
        """Assigns consecutive ``seq`` numbers to ``docs`` (dicts, updated in place), writes them
        as lines and fsyncs. Returns the docs. Raises ValueError for NaN/inf values (nothing is
        written then), OSError on I/O errors (a full disk): the lines written in part are cut off
        again, so the journal stays as it was and the next append continues its sequence."""
        if not docs:
            return docs
        lines = []
        seq = self.next_seq
        for doc in docs:
            doc["seq"] = seq
            lines.append(json.dumps(doc, allow_nan=False, separators=(",", ":")) + "\n")
            seq += 1
        data = "".join(lines).encode("utf-8")
        # One write per batch: O_APPEND keeps it contiguous; fsync makes it durable before the
        # caller publishes anything.
        good_size = os.fstat(self._fd).st_size
        try:
            written = 0
            while written < len(data):
                written += os.write(self._fd, data[written:])
            os.fsync(self._fd)
        except OSError:
            # Left in place, a half line would sit *before* the next append's lines: corruption
            # that makes the journal unreadable at the next start.
            self._truncate_quietly(good_size)
            raise
        self.next_seq = seq
        self.records.extend(docs)
        return docs

    def _truncate_quietly(self, size):
        try:
            os.ftruncate(self._fd, size)
            os.fsync(self._fd)
        except OSError:
            pass  # the open-time repair cuts a torn last line off at the next start

    def close(self):
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

