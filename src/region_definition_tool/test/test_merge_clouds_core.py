"""merge_clouds core: voxel filter, depth back-projection, cloud conversion, bag merge."""
import os
import sys

import numpy as np
import pytest
from std_msgs.msg import Header

from region_definition_tool.cloud_math import VoxelAccumulator, depth_to_points, transform_points
from region_definition_tool.merge_clouds_main import MergeConfig, merge
from region_definition_tool.msg_conv import cloud_to_xyz, xyz_to_cloud
from scd_common.pcd import read_pcd_xyz

sys.path.insert(0, os.path.dirname(__file__))
import bag_fixtures  # noqa: E402


def test_voxel_filter_gives_centroids_and_is_chunk_independent():
    rng = np.random.default_rng(1)
    points = rng.uniform(0, 1, (5000, 3))
    whole, chunked = VoxelAccumulator(0.25), VoxelAccumulator(0.25)
    whole.add(points)
    for part in np.array_split(points, 7):
        chunked.add(part)
    assert len(whole) == 64  # a 1 m cube in 0.25 m voxels
    a = whole.points()[np.lexsort(whole.points().T)]
    b = chunked.points()[np.lexsort(chunked.points().T)]
    assert np.allclose(a, b, atol=1e-5)
    in_first = points[(points < 0.25).all(axis=1)]
    assert np.any(np.all(np.isclose(a, in_first.mean(axis=0), atol=1e-5), axis=1))


def test_depth_back_projection_follows_pinhole_model():
    depth = np.zeros((3, 4))
    depth[1, 3] = 2.0
    points = depth_to_points(depth, fx=100.0, fy=50.0, cx=1.0, cy=1.0)
    assert np.allclose(points, [[(3 - 1) * 2.0 / 100.0, 0.0, 2.0]])


def test_cloud_conversion_round_trip_with_padding():
    points = np.array([[1.0, 2.0, 3.0], [np.nan, 0, 0], [4.0, 5.0, 6.0]])
    msg = xyz_to_cloud(points, Header(frame_id="f"))
    assert np.allclose(cloud_to_xyz(msg), [[1, 2, 3], [4, 5, 6]])
    # A 16-byte point (x y z + padding), as depth_image_proc produces.
    msg.point_step, msg.row_step = 16, 48
    raw = np.zeros((3, 4), dtype="<f4")
    raw[:, :3] = np.nan_to_num(points.astype("<f4"), nan=np.nan)
    msg.data = raw.tobytes()
    assert np.allclose(cloud_to_xyz(msg), [[1, 2, 3], [4, 5, 6]])


def test_transform_points_rotates_then_translates():
    quarter_z = (0.0, 0.0, np.sqrt(0.5), np.sqrt(0.5))
    out = transform_points(np.array([[1.0, 0.0, 0.0]]), (0, 0, 1), quarter_z)
    assert np.allclose(out, [[0.0, 1.0, 1.0]])


def test_merge_bag_depth_images_lands_on_the_world_floor(tmp_path):
    bag_path, out = str(tmp_path / "floor.bag"), str(tmp_path / "merged.pcd")
    bag_fixtures.write_floor_bag(bag_path)
    merge(MergeConfig(bag=bag_path, output=out, voxel_size_m=0.05, pixel_stride=1), out=open(os.devnull, "w"))
    points = read_pcd_xyz(out)
    half_x, half_y = bag_fixtures.expected_floor_extent()
    assert np.allclose(points[:, 2], 0.0, atol=1e-3)  # the floor is z = 0 in world
    assert points[:, 0].min() == pytest.approx(-half_x, abs=0.06)
    assert points[:, 0].max() == pytest.approx(1.0 + half_x, abs=0.06)  # second frame, 1 m further
    assert np.abs(points[:, 1]).max() == pytest.approx(half_y, abs=0.06)
    # Voxel filter: at most one point per 5 cm cell.
    keys = np.floor(points[:, :2] / 0.05).astype(int)
    assert len(np.unique(keys, axis=0)) == len(points)


def test_merge_without_tf_reports_why(tmp_path):
    import rosbag
    from sensor_msgs.msg import Image
    bag_path = str(tmp_path / "notf.bag")
    with rosbag.Bag(bag_path, "w") as bag:
        bag.write("/cloud", xyz_to_cloud(np.ones((3, 3)), Header(frame_id="cam")))
        bag.write("/other", Image())
    with pytest.raises(ValueError, match="no message could be used"):
        merge(MergeConfig(bag=bag_path, output=str(tmp_path / "x.pcd")), out=open(os.devnull, "w"))


def test_merge_config_rejects_bad_values():
    with pytest.raises(ValueError, match="voxel_size_m"):
        MergeConfig(voxel_size_m=0).validate()
    with pytest.raises(ValueError, match="pixel_stride"):
        MergeConfig(pixel_stride=0).validate()
