"""Binary <-> full conversion agrees with what liboctomap makes of the same tree."""
import fixture_tool
import pytest
from octomap_file_tools.octree_convert import binary_to_full, convert, full_to_binary
from octomap_file_tools.octree_file import OctreeFileError, read_octree_file, write_octree_file


def test_full_to_binary_is_byte_identical_to_liboctomap_write_binary(fixtures, tmp_path):
    reference = tmp_path / "reference.bt"
    fixture_tool.run("tobinary", fixtures / "scene.ot", reference)
    ours = full_to_binary(read_octree_file(str(fixtures / "scene.ot")))
    assert ours.body == read_octree_file(str(reference)).body
    assert ours.size == read_octree_file(str(reference)).size


def test_binary_to_full_loads_with_the_same_leaves(fixtures, tmp_path):
    out = tmp_path / "converted.ot"
    write_octree_file(str(out), binary_to_full(read_octree_file(str(fixtures / "scene.bt"))))
    assert fixture_tool.run("leaves", out) == fixture_tool.run("leaves", fixtures / "scene.bt")
    assert fixture_tool.check(out)[1] == fixture_tool.check(fixtures / "scene.bt")[1]


def test_full_binary_full_round_trip_keeps_every_leaf_class(fixtures, tmp_path):
    back = binary_to_full(full_to_binary(read_octree_file(str(fixtures / "scene.ot"))))
    out = tmp_path / "back.ot"
    write_octree_file(str(out), back)
    assert fixture_tool.run("leaves", out) == fixture_tool.run("leaves", fixtures / "scene.bt")


def test_empty_trees_convert_to_empty_trees(fixtures):
    assert full_to_binary(read_octree_file(str(fixtures / "empty.ot"))).size == 0
    assert binary_to_full(read_octree_file(str(fixtures / "empty.bt"))).size == 0


def test_convert_is_identity_for_the_same_kind(fixtures):
    tree = read_octree_file(str(fixtures / "scene.bt"))
    assert convert(tree, binary=True) is tree


def test_color_trees_are_not_converted(fixtures):
    with pytest.raises(OctreeFileError, match="OcTree only"):
        convert(read_octree_file(str(fixtures / "color.ot")), binary=True)
