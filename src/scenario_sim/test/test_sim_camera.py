"""Ray casting: a rendered box gives points on its faces, exactly without noise and within the
noise model with it."""
import numpy as np
import pytest

from scenario_sim.camera import CameraConfig, cast_rays, pixel_rays
from scenario_sim.geometry import look_at_optical, pose_to_transform
from scenario_sim.noise import DepthNoiseConfig, apply_depth_noise, edge_mask, total_axial_sigma_m
from scenario_sim.scene import Primitive
from scd_common.rotations import invert_transform

CAMERA_POSE = look_at_optical([0.0, 0.0, 1.0], [1.0, 0.0, 1.0])   # looking along world +x
BOX_HALF = np.array([0.3, 0.5, 0.4])


def _box(yaw_deg=30.0, x_m=1.8, material="matte"):
    return Primitive("b", "", pose_to_transform([x_m, 0.0, 1.0], [0, 0, yaw_deg]), BOX_HALF,
                     material)


def _points_world(depth_m, cam, pose):
    rays = pixel_rays(cam)
    pts = rays * depth_m[..., None]
    return pts @ pose[:3, :3].T + pose[:3, 3]


def _box_frame(points, box):
    return (points - box.pose[:3, 3]) @ box.pose[:3, :3]


def test_ideal_render_puts_every_point_on_the_box_surface():
    cam = CameraConfig.for_resolution("qvga")
    box = _box()
    hits = cast_rays([box], CAMERA_POSE, pixel_rays(cam), cam)
    valid = np.isfinite(hits.depth_m)
    assert valid.mean() > 0.2
    depth = np.where(valid, hits.depth_m, 0.0)
    local = _box_frame(_points_world(depth, cam, CAMERA_POSE)[valid], box)
    # On the surface: the largest normalised coordinate is exactly 1 (inside < 1, outside > 1).
    ratio = np.max(np.abs(local) / BOX_HALF, axis=1)
    assert np.abs(ratio - 1.0).max() < 1e-9
    # Yawed by +30 deg, the -x face and the +y face turn towards the camera; no top or bottom.
    axis = np.argmax(np.abs(local) / BOX_HALF, axis=1)
    sign = np.sign(local[np.arange(len(local)), axis]).astype(int)
    assert set(zip(axis.tolist(), sign.tolist())) == {(0, -1), (1, 1)}


def test_ideal_render_depth_of_a_face_on_box_matches_geometry():
    cam = CameraConfig.for_resolution("vga")
    box = _box(yaw_deg=0.0, x_m=2.0)
    hits = cast_rays([box], CAMERA_POSE, pixel_rays(cam), cam)
    centre = hits.depth_m[cam.height_px // 2, cam.width_px // 2]
    assert centre == pytest.approx(2.0 - BOX_HALF[0])
    assert hits.cos_incidence[cam.height_px // 2, cam.width_px // 2] == pytest.approx(1.0)
    # Box half-width 0.5 m at 1.7 m subtends 2 * fx * 0.5 / 1.7 pixels across.
    row = np.isfinite(hits.depth_m[cam.height_px // 2])
    assert row.sum() == pytest.approx(2 * cam.fx * 0.5 / 1.7, abs=2)


def test_nearest_of_two_boxes_occludes_the_other():
    cam = CameraConfig.for_resolution("qvga")
    near, far = _box(yaw_deg=0.0, x_m=1.5), _box(yaw_deg=0.0, x_m=3.0)
    hits = cast_rays([far, near], CAMERA_POSE, pixel_rays(cam), cam)
    assert hits.index[cam.height_px // 2, cam.width_px // 2] == 1
    assert hits.depth_m[cam.height_px // 2, cam.width_px // 2] == pytest.approx(1.2)


def test_box_behind_camera_is_not_seen():
    cam = CameraConfig.for_resolution("qvga")
    hits = cast_rays([_box(x_m=-2.0)], CAMERA_POSE, pixel_rays(cam), cam)
    assert not np.isfinite(hits.depth_m).any()


def test_camera_inside_a_box_sees_nothing_of_it():
    cam = CameraConfig.for_resolution("qvga")
    pose = invert_transform(invert_transform(CAMERA_POSE))
    hits = cast_rays([_box(x_m=0.1)], pose, pixel_rays(cam), cam)
    assert not np.isfinite(hits.depth_m).any()


def test_noisy_render_stays_within_the_noise_model():
    cam = CameraConfig.for_resolution("vga")
    noise = DepthNoiseConfig(random_dropout_prob=0.0)
    box = _box()
    ideal = cast_rays([box], CAMERA_POSE, pixel_rays(cam), cam)
    ideal_z = np.where(np.isfinite(ideal.depth_m), ideal.depth_m, 10.0)
    rng = np.random.default_rng(3)
    jitter = rng.normal(0.0, noise.lateral_sigma_px, ideal.depth_m.shape + (2,))
    hits = cast_rays([box], CAMERA_POSE, pixel_rays(cam, jitter), cam)
    depth = apply_depth_noise(noise, cam, hits, np.zeros(ideal.depth_m.shape, bool), rng)
    # Away from the silhouette and the box's vertical edge, where jitter may pick another surface.
    edges = edge_mask(ideal.depth_m, 0.01) | (np.abs(np.gradient(ideal_z, axis=1)) > 0.02)
    interior = ~_dilate(edges, 5) & np.isfinite(ideal.depth_m) & (depth > 0)
    assert interior.sum() > 10000
    z = ideal.depth_m[interior]
    grad = np.hypot(*np.gradient(ideal_z))[interior]
    q_step = z ** 2 / (noise.vga_focal_px * noise.baseline_m * noise.disparity_subpixel)
    sigma = np.sqrt(total_axial_sigma_m(noise, z) ** 2 + (grad * noise.lateral_sigma_px) ** 2
                    + q_step ** 2 / 12)
    err = np.abs(depth[interior] - z)
    assert np.mean(err < 3 * sigma) > 0.99
    assert np.all(err < 6 * sigma + q_step)


def _dilate(mask, r):
    out = mask.copy()
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out |= np.roll(np.roll(mask, dy, axis=0), dx, axis=1)
    return out


def test_intrinsics_follow_the_field_of_view():
    cam = CameraConfig.for_resolution("vga")
    assert cam.fx == pytest.approx(320 / np.tan(np.radians(29)))
    assert cam.fy == pytest.approx(240 / np.tan(np.radians(22.5)))
    assert (cam.cx, cam.cy) == (319.5, 239.5)
    with pytest.raises(ValueError, match="resolution"):
        CameraConfig.for_resolution("hd")
