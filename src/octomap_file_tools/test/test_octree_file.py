"""Our .ot/.bt reader and writer against files that liboctomap itself writes and reads."""
import os

import fixture_tool
import pytest
from octomap_file_tools.octree_file import (OctreeFileError, Octree, parse_octree_bytes,
                                            read_octree_file, serialise_octree, write_octree_file)


def body_of(path) -> bytes:
    data = open(path, "rb").read()
    return data[data.index(b"\ndata\n") + len(b"\ndata\n"):]


@pytest.mark.parametrize("name", ["scene.ot", "scene.bt", "empty.ot", "empty.bt", "color.ot"])
def test_reads_liboctomap_files_with_their_node_count(fixtures, name):
    tree = read_octree_file(str(fixtures / name))
    tree_id, size, res = fixture_tool.check(fixtures / name)[:3]
    assert (tree.tree_id, tree.size, tree.resolution) == (tree_id, int(size), float(res))
    assert tree.binary == name.endswith(".bt")


@pytest.mark.parametrize("name", ["scene.ot", "scene.bt", "empty.ot", "empty.bt", "color.ot"])
def test_rewritten_file_keeps_body_byte_exact_and_loads_in_liboctomap(fixtures, tmp_path, name):
    out = tmp_path / name
    write_octree_file(str(out), read_octree_file(str(fixtures / name)))
    assert body_of(out) == body_of(fixtures / name)
    assert fixture_tool.check(out) == fixture_tool.check(fixtures / name)
    if name.startswith("scene"):
        assert fixture_tool.run("leaves", out) == fixture_tool.run("leaves", fixtures / name)


def test_scene_fixture_is_not_trivial(fixtures):
    """The round trips above only mean something if the scene has pruned and fine leaves."""
    leaves = [line.split() for line in fixture_tool.run("leaves", fixtures / "scene.ot").splitlines()]
    sizes = {float(leaf[3]) for leaf in leaves}
    assert len(leaves) > 100 and len(sizes) > 2
    assert {leaf[4] for leaf in leaves} == {"0", "1"}


def corrupt(fixtures, tmp_path, name, edit):
    data = edit(open(fixtures / name, "rb").read())
    path = tmp_path / ("bad_" + name)
    path.write_bytes(data)
    return str(path)


@pytest.mark.parametrize("name", ["scene.ot", "scene.bt"])
def test_wrong_first_line_is_refused(fixtures, tmp_path, name):
    path = corrupt(fixtures, tmp_path, name, lambda d: b"# Not an octree" + d[d.index(b"\n"):])
    with pytest.raises(OctreeFileError, match="not an OctoMap file"):
        read_octree_file(path)


@pytest.mark.parametrize("name", ["scene.ot", "scene.bt"])
def test_truncated_body_is_refused(fixtures, tmp_path, name):
    path = corrupt(fixtures, tmp_path, name, lambda d: d[:-7])
    with pytest.raises(OctreeFileError, match="truncated"):
        read_octree_file(path)


@pytest.mark.parametrize("name", ["scene.ot", "scene.bt"])
def test_header_size_mismatch_is_refused(fixtures, tmp_path, name):
    size = fixture_tool.check(fixtures / name)[1]
    path = corrupt(fixtures, tmp_path, name,
                   lambda d: d.replace(f"size {size}\n".encode(), f"size {int(size) + 1}\n".encode(), 1))
    with pytest.raises(OctreeFileError, match="header says size"):
        read_octree_file(path)


def test_trailing_bytes_are_refused(fixtures, tmp_path):
    path = corrupt(fixtures, tmp_path, "scene.bt", lambda d: d + b"\x00\x00")
    with pytest.raises(OctreeFileError, match="trailing bytes"):
        read_octree_file(path)


def test_header_without_data_line_is_refused(fixtures, tmp_path):
    path = corrupt(fixtures, tmp_path, "scene.ot", lambda d: d[:d.index(b"\ndata\n")])
    with pytest.raises(OctreeFileError, match="no 'data' line"):
        read_octree_file(path)


def test_unknown_tree_class_is_refused_for_full_data(fixtures, tmp_path):
    path = corrupt(fixtures, tmp_path, "scene.ot", lambda d: d.replace(b"id OcTree", b"id MysteryOcTree", 1))
    with pytest.raises(OctreeFileError, match="unsupported octree class 'MysteryOcTree'"):
        read_octree_file(path)


@pytest.mark.parametrize("res", [b"0", b"-0.1", b"nan", b"abc"])
def test_invalid_resolution_is_refused(fixtures, tmp_path, res):
    path = corrupt(fixtures, tmp_path, "scene.bt", lambda d: d.replace(b"res 0.05", b"res " + res, 1))
    with pytest.raises(OctreeFileError):
        read_octree_file(path)


def test_directory_and_missing_path_are_not_files(tmp_path):
    for path in (str(tmp_path), str(tmp_path / "missing.ot")):
        with pytest.raises(OctreeFileError, match="not a file"):
            read_octree_file(path)


def test_extension_must_match_the_tree_kind(fixtures, tmp_path):
    with pytest.raises(OctreeFileError, match=r"must go to a \.ot file"):
        write_octree_file(str(tmp_path / "x.bt"), read_octree_file(str(fixtures / "scene.ot")))
    assert os.listdir(tmp_path) == []


def test_failed_write_leaves_old_file_and_no_temporary(fixtures, tmp_path, monkeypatch):
    out = tmp_path / "map.bt"
    out.write_bytes(b"old contents")

    def failing_fsync(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", failing_fsync)
    with pytest.raises(OSError):
        write_octree_file(str(out), read_octree_file(str(fixtures / "scene.bt")))
    assert out.read_bytes() == b"old contents"
    assert os.listdir(tmp_path) == ["map.bt"]


def test_missing_directory_is_a_clear_octree_error(fixtures, tmp_path):
    with pytest.raises(OctreeFileError, match="cannot write in"):
        write_octree_file(str(tmp_path / "missing" / "map.bt"), read_octree_file(str(fixtures / "scene.bt")))


def test_serialised_header_parses_back_to_the_same_tree(fixtures):
    tree = read_octree_file(str(fixtures / "scene.bt"))
    assert parse_octree_bytes(serialise_octree(tree)) == tree
    assert isinstance(tree, Octree)


@pytest.mark.parametrize("name", ["scene.bt", "scene.ot"])
def test_octomap_tools_convert_octree_reads_our_files(fixtures, tmp_path, name):
    """Debian's octomap-tools (liboctomap's own CLI) accepts what we write, and agrees on its content."""
    import subprocess

    ours = tmp_path / ("ours_" + name)
    write_octree_file(str(ours), read_octree_file(str(fixtures / name)))
    converted = tmp_path / "converted.ot"
    subprocess.run(["convert_octree", str(ours), str(converted)], check=True, capture_output=True)
    assert fixture_tool.run("leaves", converted) == fixture_tool.run("leaves", fixtures / name)
