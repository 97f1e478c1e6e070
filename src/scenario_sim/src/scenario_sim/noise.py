"""Depth sensor noise of a structured-light camera (Xtion PRO LIVE / Kinect v1).

Model, in the order applied by ``apply_depth_noise``:
1. lateral noise: each pixel's ray is jittered by N(0, lateral_sigma_px) pixels (see
   ``lateral_jitter``), so edges wander like a real sensor's;
2. missing pixels: at depth edges (a neighbour more than edge_jump_m away), at grazing incidence
   (probability ramping from grazing_start_deg to grazing_full_deg), on thin metal parts
   (metal_dropout_prob) and at random (random_dropout_prob);
3. axial noise: z += N(0, sigma(z)), sigma(z) = a + b (z - z0)^2 (Nguyen, Izadi, Lovell 2012);
4. disparity quantisation: the device measures disparity d = f B / z in steps of
   1 / disparity_subpixel px, f being the VGA focal length (QVGA is down-sampled from VGA);
5. range: depths outside [min_range_m, max_range_m] become 0 (no reading), as OpenNI reports.
"""
from dataclasses import dataclass

import numpy as np

from .geometry import make_transform, rpy_to_matrix


@dataclass
class DepthNoiseConfig:
    """Parameters of the depth noise; set a term to 0 to switch it off."""

    axial_a_m: float = 0.0012          # sigma at z0 [m]
    axial_b_per_m: float = 0.0019      # growth [m / m^2] of sigma with (z - z0)^2
    axial_z0_m: float = 0.4
    lateral_sigma_px: float = 0.8
    baseline_m: float = 0.075          # projector-camera baseline
    disparity_subpixel: int = 8        # disparity steps per pixel; 0 = no quantisation
    vga_focal_px: float = 577.3        # 320 / tan(29 deg)
    edge_jump_m: float = 0.05
    edge_dropout_prob: float = 0.8
    grazing_start_deg: float = 70.0
    grazing_full_deg: float = 85.0
    metal_dropout_prob: float = 0.35
    random_dropout_prob: float = 0.002

    def validate(self):
        """Raise ValueError on negative sigmas or probabilities outside [0, 1]."""
        for name in ("axial_a_m", "axial_b_per_m", "lateral_sigma_px", "edge_jump_m",
                     "baseline_m", "vga_focal_px"):
            if getattr(self, name) < 0:
                raise ValueError(f"depth noise {name} must be >= 0")
        for name in ("edge_dropout_prob", "metal_dropout_prob", "random_dropout_prob"):
            if not 0 <= getattr(self, name) <= 1:
                raise ValueError(f"depth noise {name} must be in [0, 1]")
        if not 0 <= self.grazing_start_deg < self.grazing_full_deg <= 90:
            raise ValueError("depth noise needs 0 <= grazing_start_deg < grazing_full_deg <= 90")
        if self.disparity_subpixel < 0:
            raise ValueError("depth noise disparity_subpixel must be >= 0")
        return self

    @classmethod
    def ideal(cls):
        """No noise at all (useful to test geometry)."""
        return cls(axial_a_m=0, axial_b_per_m=0, lateral_sigma_px=0, disparity_subpixel=0,
                   edge_dropout_prob=0, grazing_start_deg=89.9, grazing_full_deg=90,
                   metal_dropout_prob=0, random_dropout_prob=0)


def axial_sigma_m(cfg, z_m):
    """Standard deviation [m] of the axial noise at depth z_m [m]."""
    return cfg.axial_a_m + cfg.axial_b_per_m * (np.asarray(z_m) - cfg.axial_z0_m) ** 2


def quantise_disparity(cfg, z_m):
    """Depth [m] after rounding its disparity to 1 / disparity_subpixel px (0 or inf kept)."""
    if cfg.disparity_subpixel == 0:
        return z_m
    fb = cfg.vga_focal_px * cfg.baseline_m
    with np.errstate(divide="ignore", invalid="ignore"):
        steps = np.round(fb / z_m * cfg.disparity_subpixel)
        return np.where(steps > 0, fb * cfg.disparity_subpixel / steps, np.inf)


def lateral_jitter(cfg, shape, rng):
    """Per-pixel (H, W, 2) ray offsets [px] for lateral noise, or None when switched off."""
    if cfg.lateral_sigma_px <= 0:
        return None
    # float32 halves the cost of the largest random draw of a frame; sub-pixel offsets need no more.
    return cfg.lateral_sigma_px * rng.standard_normal(tuple(shape) + (2,), dtype=np.float32)


def edge_mask(depth_m, jump_m):
    """Pixels with a 4-neighbour whose depth differs by more than jump_m (inf counts as far)."""
    d = np.where(np.isfinite(depth_m), depth_m, 1e6)
    mask = np.zeros(d.shape, dtype=bool)
    dy = np.abs(np.diff(d, axis=0)) > jump_m
    dx = np.abs(np.diff(d, axis=1)) > jump_m
    mask[1:] |= dy
    mask[:-1] |= dy
    mask[:, 1:] |= dx
    mask[:, :-1] |= dx
    return mask


def dropout_mask(cfg, hits, is_metal, rng):
    """Boolean (H, W) mask of pixels the sensor does not return, from edges, angle and material."""
    shape = hits.depth_m.shape
    u = rng.random(shape)
    drop = edge_mask(hits.depth_m, cfg.edge_jump_m) & (u < cfg.edge_dropout_prob)
    angle = np.degrees(np.arccos(np.clip(hits.cos_incidence, 0.0, 1.0)))
    p_grazing = np.clip((angle - cfg.grazing_start_deg)
                        / (cfg.grazing_full_deg - cfg.grazing_start_deg), 0.0, 1.0)
    drop |= rng.random(shape) < p_grazing
    drop |= is_metal & (rng.random(shape) < cfg.metal_dropout_prob)
    drop |= rng.random(shape) < cfg.random_dropout_prob
    return drop


def apply_depth_noise(cfg, cam_cfg, hits, is_metal, rng):
    """Noisy depth image [m] from ray hits; 0 where the sensor gives no reading.

    hits: camera.RayHits (already cast with lateral jitter), is_metal: (H, W) bool.
    """
    z = hits.depth_m.copy()
    z[dropout_mask(cfg, hits, is_metal, rng)] = np.inf
    finite = np.isfinite(z)
    z[finite] += rng.normal(0.0, 1.0, size=int(finite.sum())) * axial_sigma_m(cfg, z[finite])
    z = quantise_disparity(cfg, z)
    valid = np.isfinite(z) & (z >= cam_cfg.min_range_m) & (z <= cam_cfg.max_range_m)
    return np.where(valid, z, 0.0)


def depth_to_mm(depth_m):
    """16UC1 depth image [mm] (0 = no reading) from a depth image in metres."""
    return np.clip(np.round(depth_m * 1000.0), 0, 65535).astype(np.uint16)


@dataclass
class CalibrationErrorConfig:
    """Spread of the constant per-recording camera pose error (extrinsic calibration error)."""

    translation_sigma_m: float = 0.005
    rotation_sigma_deg: float = 0.3

    def validate(self):
        """Raise ValueError on negative spreads."""
        if self.translation_sigma_m < 0 or self.rotation_sigma_deg < 0:
            raise ValueError("calibration error sigmas must be >= 0")
        return self


def sample_calibration_error(cfg, rng):
    """(4x4 offset, translation [m], rpy [deg]); the camera really is at nominal @ offset."""
    trans = rng.normal(0.0, cfg.translation_sigma_m, 3)
    rpy_deg = rng.normal(0.0, cfg.rotation_sigma_deg, 3)
    return make_transform(rpy_to_matrix(*np.radians(rpy_deg)), trans), trans, rpy_deg
