"""Journal durability: torn last lines, restart continues the sequence, corruption is loud."""

import json

import pytest

from wm_json_bridge.journal import Journal, JournalError, read_journal


def write_docs(path, n):
    j = Journal(str(path))
    j.append([{"type": "t", "i": i} for i in range(n)])
    j.close()


def test_sequence_starts_at_one_and_is_contiguous(tmp_path):
    path = tmp_path / "j.jsonl"
    write_docs(path, 3)
    assert [r["seq"] for r in read_journal(str(path)).records] == [1, 2, 3]


def test_restart_continues_the_sequence(tmp_path):
    path = tmp_path / "j.jsonl"
    write_docs(path, 2)
    j = Journal(str(path))
    assert j.next_seq == 3
    docs = j.append([{"type": "t"}])
    assert docs[0]["seq"] == 3
    j.close()
    assert [r["seq"] for r in read_journal(str(path)).records] == [1, 2, 3]


def test_reader_ignores_a_torn_last_line(tmp_path):
    path = tmp_path / "j.jsonl"
    write_docs(path, 2)
    with open(path, "ab") as f:
        f.write(b'{"seq": 3, "type": "t", "i"')
    result = read_journal(str(path))
    assert [r["seq"] for r in result.records] == [1, 2]
    assert result.torn_tail.startswith(b'{"seq": 3')


def test_reader_ignores_a_garbled_last_line_with_newline(tmp_path):
    path = tmp_path / "j.jsonl"
    write_docs(path, 2)
    with open(path, "ab") as f:
        f.write(b"\x00\x00\x00\x00\n")  # block-level torn write: zeros where data should be
    assert [r["seq"] for r in read_journal(str(path)).records] == [1, 2]


def test_open_repairs_a_torn_line_and_keeps_its_bytes(tmp_path):
    path = tmp_path / "j.jsonl"
    write_docs(path, 2)
    with open(path, "ab") as f:
        f.write(b'{"seq": 3, "ty')
    j = Journal(str(path))
    assert j.repaired and j.next_seq == 3
    j.append([{"type": "after"}])
    j.close()
    lines = path.read_bytes().split(b"\n")
    assert lines[-1] == b""
    assert [json.loads(x)["seq"] for x in lines[:-1]] == [1, 2, 3]
    assert b'{"seq": 3, "ty' in (tmp_path / "j.jsonl.torn").read_bytes()


def test_corruption_before_the_last_line_raises_with_line_number(tmp_path):
    path = tmp_path / "j.jsonl"
    write_docs(path, 3)
    lines = path.read_bytes().split(b"\n")
    lines[1] = b"garbage"
    path.write_bytes(b"\n".join(lines))
    with pytest.raises(JournalError, match="line 2"):
        read_journal(str(path))
    with pytest.raises(JournalError):
        Journal(str(path))


def test_a_gap_in_the_sequence_raises(tmp_path):
    path = tmp_path / "j.jsonl"
    path.write_text('{"seq": 1}\n{"seq": 3}\n')
    with pytest.raises(JournalError, match="seq 3 follows 1"):
        read_journal(str(path))


def test_nan_documents_are_refused_and_nothing_is_written(tmp_path):
    path = tmp_path / "j.jsonl"
    j = Journal(str(path))
    with pytest.raises(ValueError):
        j.append([{"ok": 1}, {"bad": float("nan")}])
    assert j.next_seq == 1
    j.close()
    assert path.read_bytes() == b""


def test_missing_journal_reads_as_empty(tmp_path):
    assert read_journal(str(tmp_path / "none.jsonl")).records == []


def test_journal_directory_is_created(tmp_path):
    path = tmp_path / "a" / "b" / "j.jsonl"
    write_docs(path, 1)
    assert len(read_journal(str(path)).records) == 1


def test_wm_journal_cli_prints_documents_and_reports_a_torn_line(tmp_path, capsys):
    from wm_json_bridge.cli import journal_main

    path = tmp_path / "j.jsonl"
    j = Journal(str(path))
    j.append([{"type": "inconsistency", "event": "detected", "text": "object box_b3 missing"}])
    j.close()
    with open(path, "ab") as f:
        f.write(b'{"seq": 2')
    assert journal_main([str(path)]) == 0
    out = capsys.readouterr()
    assert "#1 inconsistency detected  object box_b3 missing" in out.out
    assert "torn last line" in out.err
