"""make_scenario output: the bag has the OpenNI2 topics, types and frames, its tf chain resolves
to the pose the renderer used, the depth lands on the scene, and the ground truth matches."""
import io
import os

import numpy as np
import pytest
import rosbag
import rospy
import tf2_py
import yaml
from geometry_msgs.msg import TransformStamped

from scenario_sim.bag_writer import write_bag
from scenario_sim.camera import pixel_rays
from scenario_sim.cli import main
from scenario_sim.noise import DepthNoiseConfig
from scenario_sim.scenario import Scenario, ScenarioConfig
from scenario_sim.scene import load_scene
from scenario_sim.trajectory import TrajectoryConfig
from scd_common.rotations import make_transform, matrix_from_quaternion

EXAMPLE_SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                             "config", "scenes", "one_rack.yaml")
OPTICAL = "camera_rgb_optical_frame"
EXPECTED_TYPES = {
    "/camera/rgb/image_raw": "sensor_msgs/Image",
    "/camera/rgb/camera_info": "sensor_msgs/CameraInfo",
    "/camera/depth_registered/image_raw": "sensor_msgs/Image",
    "/camera/depth_registered/camera_info": "sensor_msgs/CameraInfo",
    "/tf": "tf2_msgs/TFMessage",
    "/tf_static": "tf2_msgs/TFMessage",
}


@pytest.fixture(scope="module", params=["arm", "aisle"])
def recording(request, tmp_path_factory):
    out = tmp_path_factory.mktemp(request.param) / "rec.bag"
    rc = main([EXAMPLE_SCENE, "--trajectory", request.param, "--out", str(out), "--frames", "4",
               "--duration", "3", "--seed", "5", "--quiet"])
    assert rc == 0
    return request.param, out


def _messages(path, topic):
    with rosbag.Bag(str(path)) as bag:
        return [m for _, m, _ in bag.read_messages(topics=[topic])]


def _tf_buffer(path):
    buf = tf2_py.BufferCore(rospy.Duration(600))
    with rosbag.Bag(str(path)) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/tf", "/tf_static"]):
            for raw in msg.transforms:
                # rosbag yields its own generated classes; tf2 wants geometry_msgs ones.
                t = TransformStamped()
                buf_bytes = io.BytesIO()
                raw.serialize(buf_bytes)
                t.deserialize(buf_bytes.getvalue())
                if topic == "/tf_static":
                    buf.set_transform_static(t, "bag")
                else:
                    buf.set_transform(t, "bag")
    return buf


def _matrix(tf_msg):
    tr, q = tf_msg.transform.translation, tf_msg.transform.rotation
    return make_transform(matrix_from_quaternion([q.x, q.y, q.z, q.w]), [tr.x, tr.y, tr.z])


def test_bag_has_the_openni2_topics_and_types(recording):
    _, path = recording
    with rosbag.Bag(str(path)) as bag:
        info = bag.get_type_and_topic_info().topics
    assert {t: i.msg_type for t, i in info.items()} == EXPECTED_TYPES
    assert info["/camera/depth_registered/image_raw"].message_count == 4
    assert info["/camera/rgb/image_raw"].message_count == 4
    assert info["/tf_static"].message_count == 1


def test_tf_static_is_recorded_latched_like_a_static_broadcaster(recording):
    _, path = recording
    with rosbag.Bag(str(path)) as bag:
        records = list(bag.read_messages(topics=["/tf_static"], return_connection_header=True))
    assert len(records) == 1
    header = records[0][3]
    assert header["latching"] in ("1", b"1")   # bytes when read back from the file


def test_images_have_encodings_sizes_and_the_rgb_optical_frame(recording):
    _, path = recording
    depth = _messages(path, "/camera/depth_registered/image_raw")
    rgb = _messages(path, "/camera/rgb/image_raw")
    info = _messages(path, "/camera/depth_registered/camera_info")
    for d, c, i in zip(depth, rgb, info):
        assert (d.encoding, d.width, d.height, d.step) == ("16UC1", 320, 240, 640)
        assert (c.encoding, c.step) == ("rgb8", 960)
        assert d.header.frame_id == c.header.frame_id == i.header.frame_id == OPTICAL
        assert d.header.stamp == c.header.stamp == i.header.stamp
        assert i.K[0] == pytest.approx(160 / np.tan(np.radians(29)))
        mm = np.frombuffer(d.data, dtype="<u2")
        assert 0.2 < np.mean(mm > 0) < 1.0 and mm.max() <= 3500


def test_tf_chain_resolves_from_world_to_the_optical_frame_at_every_image(recording):
    _, path = recording
    buf = _tf_buffer(path)
    for img in _messages(path, "/camera/depth_registered/image_raw"):
        t = buf.lookup_transform_core("world", OPTICAL, img.header.stamp)
        assert t.header.frame_id == "world"
    chain = ["world", "base_link", "arm_base_link", "ee_link", "camera_link",
             "camera_rgb_frame", OPTICAL]
    stamp = _messages(path, "/camera/depth_registered/image_raw")[0].header.stamp
    for parent, child in zip(chain, chain[1:]):
        assert buf.can_transform_core(parent, child, stamp)[0]
    assert buf.can_transform_core("camera_link", "camera_depth_optical_frame", stamp)[0]


def test_ground_truth_file_matches_the_scene(recording):
    _, path = recording
    truth = yaml.safe_load(open(str(path).replace(".bag", "_truth.yaml")))
    assert truth["objects"] == load_scene(EXAMPLE_SCENE).ground_truth()
    assert truth["seed"] == 5 and truth["frame_id"] == "world"
    assert len(truth["calibration_error"]["translation_m"]) == 3


def _ideal_scenario(kind, calibration_error):
    cfg = ScenarioConfig(frames=3, calibration_error=calibration_error, seed=9,
                         trajectory=TrajectoryConfig(kind=kind, duration_s=2.0),
                         noise=DepthNoiseConfig.ideal())
    scene = load_scene(EXAMPLE_SCENE)
    return scene, Scenario(scene, cfg)


@pytest.mark.parametrize("kind", ["arm", "aisle"])
def test_depth_through_the_bag_tf_lands_on_scene_surfaces(kind, tmp_path):
    scene, scenario = _ideal_scenario(kind, calibration_error=False)
    path = tmp_path / "ideal.bag"
    write_bag(str(path), scenario)
    buf = _tf_buffer(path)
    prims = scene.primitives()
    for img in _messages(path, "/camera/depth_registered/image_raw"):
        world_from_cam = _matrix(buf.lookup_transform_core("world", OPTICAL, img.header.stamp))
        z = np.frombuffer(img.data, dtype="<u2").reshape(240, 320) / 1000.0
        pts = (pixel_rays(scenario.camera) * z[..., None])[z > 0]
        world = pts @ world_from_cam[:3, :3].T + world_from_cam[:3, 3]
        dist = np.min([_surface_distance(world, p) for p in prims], axis=0)
        # 1 mm rounding of the 16UC1 image, seen along slanted rays: well under 5 mm.
        assert np.percentile(dist, 99.5) < 0.005


def _surface_distance(points, prim):
    local = (points - prim.pose[:3, 3]) @ prim.pose[:3, :3]
    q = np.abs(local) - prim.half_extents_m
    outside = np.linalg.norm(np.maximum(q, 0), axis=1)
    inside = np.minimum(q.max(axis=1), 0)
    return np.abs(outside + inside)


def test_calibration_error_shifts_the_rendered_pose_but_not_the_tf():
    _, exact = _ideal_scenario("arm", calibration_error=False)
    _, offset = _ideal_scenario("arm", calibration_error=True)
    sample = exact.samples[exact.frame_indices[0]]
    assert np.allclose(exact.nominal_world_from_optical(sample),
                       offset.nominal_world_from_optical(sample))
    shift = np.linalg.norm(offset.render(sample).world_from_optical[:3, 3]
                           - exact.render(sample).world_from_optical[:3, 3])
    assert 1e-4 < shift < 0.05


def test_same_seed_gives_the_same_bag_content(tmp_path):
    paths = [tmp_path / f"r{i}.bag" for i in range(2)]
    for p in paths:
        assert main([EXAMPLE_SCENE, "--out", str(p), "--frames", "2", "--duration", "1",
                     "--seed", "3", "--quiet"]) == 0
    a, b = (_messages(p, "/camera/depth_registered/image_raw") for p in paths)
    assert [m.data for m in a] == [m.data for m in b]


def test_bad_scene_exits_with_code_2_and_a_message(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("objects:\n  - {id: x, type: spaceship, pose: {position: [0, 0, 0]}}\n")
    assert main([str(bad), "--out", str(tmp_path / "x.bag"), "--quiet"]) == 2
    assert "type must be one of" in capsys.readouterr().err
    assert not (tmp_path / "x.bag").exists()


def test_scene_without_rack_is_rejected(tmp_path, capsys):
    scene = tmp_path / "norack.yaml"
    scene.write_text("objects:\n  - {id: p, type: person, pose: {position: [0, 0, 0]}}\n")
    assert main([str(scene), "--out", str(tmp_path / "x.bag"), "--quiet"]) == 2
    assert "no rack" in capsys.readouterr().err


def test_fleet_robot_has_its_topics_under_its_namespace_and_prefixed_frames(tmp_path, capsys):
    out = tmp_path / "r2.bag"
    assert main([EXAMPLE_SCENE, "--trajectory", "aisle", "--out", str(out), "--frames", "2",
                 "--duration", "1", "--robot", "robot_2", "--quiet"]) == 0
    with rosbag.Bag(str(out)) as bag:
        topics = set(bag.get_type_and_topic_info().topics)
    assert topics == {t if t.startswith("/tf") else "/robot_2" + t for t in EXPECTED_TYPES}
    img = _messages(out, "/robot_2/camera/depth_registered/image_raw")[0]
    assert img.header.frame_id == "robot_2/" + OPTICAL
    buf = _tf_buffer(out)
    chain = ["world", "robot_2/base_link", "robot_2/arm_base_link", "robot_2/ee_link",
             "robot_2/camera_link", "robot_2/camera_rgb_frame", "robot_2/" + OPTICAL]
    for parent, child in zip(chain, chain[1:]):
        assert buf.can_transform_core(parent, child, img.header.stamp)[0]
    assert main([EXAMPLE_SCENE, "--out", str(tmp_path / "x.bag"), "--robot", "robot/2",
                 "--quiet"]) == 2
    assert "--robot 'robot/2'" in capsys.readouterr().err
