"""launch/record.launch with no camera attached (as in CI): the driver's clear message reaches
the user and the launch ends by itself instead of recording an empty bag forever.
Starts its own master on a free port via roslaunch -p."""
import glob
import os
import socket
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
RECORD = os.path.join(HERE, "..", "..", "..", "launch", "record.launch")


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_record_launch_without_device_stops_with_the_driver_message(tmp_path):
    port = _free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_HOME=str(tmp_path))
    result = subprocess.run(
        ["roslaunch", "-p", str(port), os.path.abspath(RECORD), f"bag:={tmp_path}/rec"],
        env=env, capture_output=True, text=True, timeout=90)
    output = result.stdout + result.stderr
    assert "no OpenNI2 device found" in output, output
    assert "REQUIRED process [camera/driver" in output, output
    assert "cannot launch node" not in output, output
    # Nothing complete was recorded.
    assert glob.glob(str(tmp_path / "rec*.bag")) == []


def _roslaunch(*args):
    result = subprocess.run(["roslaunch", *args], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stdout + result.stderr
    return result.stdout


def test_record_launch_publishes_the_camera_frames_with_tf2_ros():
    # camera_frames.test checks what these publishers send; here, that record.launch starts them.
    launch = os.path.abspath(RECORD)
    nodes = _roslaunch("--nodes", launch, "camera:=xtion").split()
    frames = ["/xtion_link_to_rgb", "/xtion_link_to_depth", "/xtion_rgb_to_optical", "/xtion_depth_to_optical"]
    assert set(frames) <= set(nodes), nodes
    command = _roslaunch("--args", "/xtion_rgb_to_optical", launch, "camera:=xtion")
    assert "tf2_ros/static_transform_publisher 0 0 0 -0.5 0.5 -0.5 0.5 xtion_rgb_frame " \
           "xtion_rgb_optical_frame" in command, command
    assert not set(frames) & set(_roslaunch("--nodes", launch, "camera:=xtion", "publish_tf:=false").split())
