"""The build_octree CLI end to end: a bag written here in, an octree file and exit status out."""
import subprocess

import pytest
import rosbag
import rospy
from catkin.find_in_workspaces import find_in_workspaces
from geometry_msgs.msg import TransformStamped
from sensor_msgs import point_cloud2
from std_msgs.msg import Header
from tf2_msgs.msg import TFMessage


def find_build_octree():
    """The sourced workspace's binary, as rosrun finds it."""
    found = find_in_workspaces(search_dirs=["libexec"], project="scd_core", path="build_octree",
                               first_match_only=True)
    assert found, "build_octree not found; build and source devel/setup.bash"
    return found[0]


def run(*args):
    return subprocess.run([find_build_octree()] + [str(a) for a in args], capture_output=True, text=True,
                          timeout=60)


def write_bag(path, cloud_frame):
    """/tf_static world -> camera 1 m up; one cloud of a wall 1 m ahead of the camera."""
    stamp = rospy.Time(10)
    t = TransformStamped()
    t.header.frame_id, t.header.stamp, t.child_frame_id = "world", stamp, "camera"
    t.transform.translation.z = 1.0
    t.transform.rotation.w = 1.0
    wall = [(1.0, y * 0.02, z * 0.02) for y in range(-10, 11) for z in range(-10, 11)]
    cloud = point_cloud2.create_cloud_xyz32(Header(frame_id=cloud_frame, stamp=stamp), wall)
    with rosbag.Bag(str(path), "w") as bag:
        bag.write("/tf_static", TFMessage(transforms=[t]), stamp)
        bag.write("/cloud", cloud, stamp)
    return str(path)


def test_help_and_bad_arguments_print_the_usage_and_exit_2():
    for args, message in (((), "--bag and --out are required"), (("--bag",), "missing value after --bag"),
                          (("--bag", "x", "--out", "y", "--bogus", "1"), "unknown option --bogus")):
        r = run(*args)
        assert r.returncode == 2, r.stderr
        assert message in r.stderr and "usage: build_octree" in r.stderr
    r = run("--help")
    assert r.returncode == 2 and r.stderr.startswith("usage: build_octree")


def test_an_unreadable_bag_is_an_error_and_writes_nothing(tmp_path):
    out = tmp_path / "x.bt"
    r = run("--bag", tmp_path / "missing.bag", "--out", out)
    assert r.returncode == 1
    assert "build_octree: ERROR: cannot read bag" in r.stderr
    assert not out.exists()


@pytest.mark.parametrize("name", ["map.bt", "map.ot"])
def test_a_cloud_bag_becomes_an_octree_file(tmp_path, name):
    bag = write_bag(tmp_path / "rec.bag", "camera")
    out = tmp_path / name
    r = run("--bag", bag, "--out", out, "--cloud-topic", "/cloud", "--resolution", "0.1")
    assert r.returncode == 0, r.stderr
    assert "1 of 1 frames integrated (0 without tf" in r.stderr
    assert "resolution 0.1 m" in r.stderr
    header = b"# Octomap OcTree binary file" if name.endswith(".bt") else b"# Octomap OcTree file"
    assert out.read_bytes().startswith(header)


def test_progress_into_a_log_is_plain_lines_without_carriage_returns(tmp_path):
    bag = write_bag(tmp_path / "rec.bag", "camera")
    r = run("--bag", bag, "--out", tmp_path / "map.bt", "--cloud-topic", "/cloud")
    assert r.returncode == 0, r.stderr
    assert "\r" not in r.stderr
    assert "build_octree: 100%" in r.stderr


def test_nothing_integrated_warns_and_exits_3(tmp_path):
    bag = write_bag(tmp_path / "rec.bag", "not_in_tf")
    r = run("--bag", bag, "--out", tmp_path / "map.bt", "--cloud-topic", "/cloud")
    assert r.returncode == 3
    assert "0 of 1 frames integrated (1 without tf" in r.stderr
    assert "WARNING: nothing integrated" in r.stderr


def test_the_cli_does_not_link_roscpp():
    """The bag reader needs rosbag_storage and message headers, not a ROS node's runtime."""
    libs = subprocess.run(["ldd", find_build_octree()], capture_output=True, text=True, check=True).stdout
    assert "librosbag_storage" in libs
    assert "libroscpp.so" not in libs
