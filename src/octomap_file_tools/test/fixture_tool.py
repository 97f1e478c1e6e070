"""Locate and run the liboctomap-based octree_fixture_tool that the package's tests build."""
import subprocess

from catkin.find_in_workspaces import find_in_workspaces


def tool_path() -> str:
    found = find_in_workspaces(["libexec"], project="octomap_file_tools", path="octree_fixture_tool")
    if not found:
        raise RuntimeError("octree_fixture_tool not built: run catkin_make (CATKIN_ENABLE_TESTING=ON) first")
    return found[0]


def run(*args) -> str:
    """Run the tool; returns stdout. :raises subprocess.CalledProcessError: on a non-zero exit."""
    result = subprocess.run([tool_path(), *map(str, args)], check=True, capture_output=True, text=True)
    return result.stdout


def check(path) -> list:
    """liboctomap's view of a file: [id, size, res, leaves, occupied] as strings."""
    return run("check", path).split()
