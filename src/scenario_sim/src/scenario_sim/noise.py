"""Depth sensor noise of a structured-light camera (Xtion PRO LIVE / Kinect v1).

A real Kinect's depth error has two parts (measured against mOSD captures, see
eval/results/sim_vs_real.md): a small per-frame (temporal) noise, and a larger error that stays
the same from capture to capture of one camera and is partly smooth over ~15 px. Model, in the
order applied (``Scenario.render``, ``apply_depth_noise``):
1. lateral noise: rays of pixels on a depth edge (and lateral_edge_band_px around it) are
   jittered by N(0, lateral_sigma_px) px every frame (see ``lateral_jitter``, ``jitter_band``),
   so silhouettes wander like a real sensor's; flat and slanted surfaces are not jittered;
2. missing pixels: at depth edges (a neighbour more than edge_jump_m away), at grazing incidence
   (probability ramping from grazing_start_deg to grazing_full_deg), on thin metal parts
   (metal_dropout_prob) and at random (random_dropout_prob);
3. fixed axial error: z += sigma(z) F(u, v), sigma(z) = a + b (z - z0)^2 (Nguyen, Izadi, Lovell
   2012), F a unit-normal field drawn once per device (``fixed_depth_error``), part of it smooth;
4. temporal axial noise: z += N(0, temporal_per_m z^2), fresh every frame;
5. disparity quantisation: the device measures disparity d = f B / z in steps of
   1 / disparity_subpixel px, f being the VGA focal length (QVGA is down-sampled from VGA);
6. range: depths outside [min_range_m, max_range_m] become 0 (no reading), as OpenNI reports.
"""
from dataclasses import dataclass

import numpy as np

from scd_common.rotations import make_transform, matrix_from_rpy


@dataclass
class DepthNoiseConfig:
    """Parameters of the depth noise; set a term to 0 to switch it off."""

    # Fixed (capture-invariant) axial error: sigma(z) = a + b (z - z0)^2 times a per-device
    # unit-normal field, so it is the same in every frame and every recording of one device.
    axial_a_m: float = 0.0012          # sigma at z0 [m]
    axial_b_per_m: float = 0.0019      # growth [m / m^2] of sigma with (z - z0)^2
    axial_z0_m: float = 0.4            # [m]
    # Share of the fixed field's variance that is spatially smooth, and the width [VGA px] of
    # the smoothing (a box filter applied twice, ~ a Gaussian of sigma width / 2.45; scaled with
    # the image width at QVGA). Real Kinect (mOSD): 34-55 % of a capture's plane residual
    # variance survives a 15 px box mean; 0.6 / 21 px give 31-39 % in the simulator (0.5 / 15
    # px: 21-27 %; a per-capture plane fit removes part of the smooth error).
    fixed_smooth_fraction: float = 0.6
    fixed_smooth_px: float = 21.0
    # Temporal axial noise, fresh every frame: N(0, (temporal_per_m z^2)^2) [1/m]. Fitted to the
    # capture-to-capture differences of static pixels of real Kinect captures (0.84-0.91e-3).
    temporal_per_m: float = 0.00089
    # Lateral noise [px], every frame, only on depth-edge pixels and those within
    # lateral_edge_band_px of one (a real sensor's silhouettes wander; its flat surfaces do not).
    lateral_sigma_px: float = 0.8
    lateral_edge_band_px: int = 1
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
        for name in ("axial_a_m", "axial_b_per_m", "temporal_per_m", "lateral_sigma_px",
                     "lateral_edge_band_px", "fixed_smooth_px", "edge_jump_m", "baseline_m",
                     "vga_focal_px"):
            if getattr(self, name) < 0:
                raise ValueError(f"depth noise {name} must be >= 0")
        for name in ("edge_dropout_prob", "metal_dropout_prob", "random_dropout_prob",
                     "fixed_smooth_fraction"):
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
        return cls(axial_a_m=0, axial_b_per_m=0, temporal_per_m=0, lateral_sigma_px=0,
                   disparity_subpixel=0,
                   edge_dropout_prob=0, grazing_start_deg=89.9, grazing_full_deg=90,
                   metal_dropout_prob=0, random_dropout_prob=0)


def axial_sigma_m(cfg, z_m):
    """Standard deviation [m] of the fixed axial error at depth z_m [m]."""
    return cfg.axial_a_m + cfg.axial_b_per_m * (np.asarray(z_m) - cfg.axial_z0_m) ** 2


def temporal_sigma_m(cfg, z_m):
    """Standard deviation [m] of the per-frame axial noise at depth z_m [m]."""
    return cfg.temporal_per_m * np.asarray(z_m) ** 2


def total_axial_sigma_m(cfg, z_m):
    """Standard deviation [m] of the axial error of one frame (fixed and temporal together)."""
    return np.hypot(axial_sigma_m(cfg, z_m), temporal_sigma_m(cfg, z_m))


def _box_mean(a, width, axis):
    """Mean over a centred window of width samples along axis (edges reflected)."""
    lo = width // 2
    hi = width - 1 - lo
    pad = [(0, 0)] * a.ndim
    pad[axis] = (lo + 1, hi)
    c = np.cumsum(np.pad(a, pad, mode="reflect"), axis=axis)
    n = a.shape[axis]
    return (np.take(c, np.arange(width, width + n), axis=axis)
            - np.take(c, np.arange(n), axis=axis)) / width


def fixed_depth_error(cfg, shape, rng):
    """Unit-normal (H, W) float32 field of a device's fixed axial error (multiply by sigma(z)).

    fixed_smooth_fraction of its variance is a white normal field box-filtered twice over
    fixed_smooth_px (VGA px, scaled by W / 640) and renormalised to zero mean, unit std; the
    rest is white. Draw it once per device and pass it to every frame's apply_depth_noise.
    """
    white = rng.standard_normal(shape, dtype=np.float32)
    w = cfg.fixed_smooth_fraction
    width = int(round(cfg.fixed_smooth_px * shape[1] / 640.0))
    if w <= 0 or width < 2:
        return white
    smooth = rng.standard_normal(shape, dtype=np.float32).astype(np.float64)
    for _ in range(2):
        for axis in (0, 1):
            smooth = _box_mean(smooth, min(width, smooth.shape[axis]), axis)
    smooth = (smooth - smooth.mean()) / max(smooth.std(), 1e-12)
    return (np.sqrt(1.0 - w) * white + np.sqrt(w) * smooth).astype(np.float32)


def quantise_disparity(cfg, z_m):
    """Depth [m] after rounding its disparity to 1 / disparity_subpixel px (0 or inf kept)."""
    if cfg.disparity_subpixel == 0:
        return z_m
    fb = cfg.vga_focal_px * cfg.baseline_m
    with np.errstate(divide="ignore", invalid="ignore"):
        steps = np.round(fb / z_m * cfg.disparity_subpixel)
        return np.where(steps > 0, fb * cfg.disparity_subpixel / steps, np.inf)


def lateral_jitter(cfg, shape, rng, mask=None):
    """Per-pixel (H, W, 2) ray offsets [px] for lateral noise, or None when switched off.

    mask: optional (H, W) bool, the pixels to jitter (see jitter_band); the others get 0.
    """
    if cfg.lateral_sigma_px <= 0 or (mask is not None and not mask.any()):
        return None
    # float32 halves the cost of the random draw; sub-pixel offsets need no more.
    if mask is None:
        return cfg.lateral_sigma_px * rng.standard_normal(tuple(shape) + (2,), dtype=np.float32)
    out = np.zeros(tuple(shape) + (2,), dtype=np.float32)
    out[mask] = cfg.lateral_sigma_px * rng.standard_normal((int(mask.sum()), 2),
                                                           dtype=np.float32)
    return out


def jitter_band(cfg, depth_m):
    """Pixels the lateral noise applies to: depth edges (edge_mask with edge_jump_m) dilated by
    lateral_edge_band_px, or None when the lateral noise is off."""
    if cfg.lateral_sigma_px <= 0:
        return None
    band = edge_mask(depth_m, cfg.edge_jump_m)
    for _ in range(int(cfg.lateral_edge_band_px)):
        grown = band.copy()
        grown[1:] |= band[:-1]
        grown[:-1] |= band[1:]
        grown[:, 1:] |= band[:, :-1]
        grown[:, :-1] |= band[:, 1:]
        band = grown
    return band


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


def apply_depth_noise(cfg, cam_cfg, hits, is_metal, rng, fixed_error=None):
    """Noisy depth image [m] from ray hits; 0 where the sensor gives no reading.

    hits: camera.RayHits (already cast with lateral jitter), is_metal: (H, W) bool,
    fixed_error: the device's (H, W) field from fixed_depth_error, the same for every frame of
    the device; None draws a fresh one from rng (right for one frame, but then two frames do
    not share the fixed error).
    """
    z = hits.depth_m.copy()
    z[dropout_mask(cfg, hits, is_metal, rng)] = np.inf
    finite = np.isfinite(z)
    zf = z[finite]
    if cfg.axial_a_m > 0 or cfg.axial_b_per_m > 0:
        if fixed_error is None:
            fixed_error = fixed_depth_error(cfg, z.shape, rng)
        z[finite] += fixed_error[finite] * axial_sigma_m(cfg, zf)
    if cfg.temporal_per_m > 0:
        z[finite] += rng.standard_normal(zf.size) * temporal_sigma_m(cfg, zf)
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
    return make_transform(matrix_from_rpy(np.radians(rpy_deg)), trans), trans, rpy_deg
