"""scd_common.paths: caller-given paths stay inside the configured directory."""
import os

import pytest

from scd_common.paths import PathError, confine_path, default_file_dir


@pytest.fixture
def root(tmp_path):
    allowed = tmp_path / "allowed"
    (allowed / "sub").mkdir(parents=True)
    (tmp_path / "outside").mkdir()
    (tmp_path / "outside" / "secret.yaml").write_text("x: 1\n")
    return allowed


def test_relative_and_absolute_paths_inside_are_accepted(root):
    assert confine_path("regions.yaml", str(root)) == str(root / "regions.yaml")
    assert confine_path("sub/a.yaml", str(root)) == str(root / "sub" / "a.yaml")
    assert confine_path(str(root / "sub" / "b.yaml"), str(root)) == str(root / "sub" / "b.yaml")
    assert confine_path("./c.yaml", str(root)) == str(root / "c.yaml")


@pytest.mark.parametrize("request_", ["../outside/secret.yaml", "sub/../../outside/secret.yaml",
                                      "sub/../a.yaml", ".."])
def test_dot_dot_is_refused_even_when_it_would_stay_inside(root, request_):
    with pytest.raises(PathError, match=r"'\.\.'"):
        confine_path(request_, str(root))


def test_absolute_path_outside_is_refused(root, tmp_path):
    for path in ["/etc/passwd", str(tmp_path / "outside" / "secret.yaml"), str(tmp_path / "allowedX.yaml")]:
        with pytest.raises(PathError, match="outside the allowed directory"):
            confine_path(path, str(root))


def test_symlinks_that_lead_out_are_refused(root, tmp_path):
    os.symlink(str(tmp_path / "outside" / "secret.yaml"), str(root / "file_link.yaml"))
    os.symlink(str(tmp_path / "outside"), str(root / "dir_link"))
    os.symlink(str(tmp_path / "outside" / "new.yaml"), str(root / "dangling.yaml"))  # a save would create it
    for path in ["file_link.yaml", "dir_link/secret.yaml", "dir_link/new.yaml", "dangling.yaml"]:
        with pytest.raises(PathError, match="outside the allowed directory"):
            confine_path(path, str(root))


def test_symlinks_that_stay_inside_and_a_symlinked_root_are_accepted(root, tmp_path):
    os.symlink("sub/target.yaml", str(root / "inner_link.yaml"))
    assert confine_path("inner_link.yaml", str(root)) == str(root / "sub" / "target.yaml")
    os.symlink(str(root), str(tmp_path / "root_link"))
    assert confine_path(str(tmp_path / "root_link" / "a.yaml"), str(tmp_path / "root_link")) == str(root / "a.yaml")


@pytest.mark.parametrize("request_", ["", ".", "a\0b.yaml"])
def test_empty_nul_and_the_directory_itself_are_refused(root, request_):
    with pytest.raises(PathError):
        confine_path(request_, str(root))


def test_no_root_refuses_everything():
    with pytest.raises(PathError, match="file_dir is empty"):
        confine_path("a.yaml", "")


def test_default_file_dir_is_the_default_files_directory(tmp_path, monkeypatch):
    assert default_file_dir(str(tmp_path / "d"), "/x/y.yaml") == str(tmp_path / "d")
    assert default_file_dir("", "/x/y.yaml") == "/x"
    monkeypatch.chdir(tmp_path)
    assert default_file_dir("", "regions.yaml") == str(tmp_path)
