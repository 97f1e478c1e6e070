"""A recording: scene + trajectory + camera + noise -> timed RGB-D frames and ground truth."""
from dataclasses import dataclass, field

import numpy as np

from .camera import CameraConfig, cast_rays, pixel_rays, recast_pixels
from scd_common.rotations import invert_transform, rpy_from_matrix
from .noise import (CalibrationErrorConfig, DepthNoiseConfig, apply_depth_noise, depth_to_mm,
                    fixed_depth_error, jitter_band, lateral_jitter, sample_calibration_error)
from .trajectory import RobotFrames, TrajectoryConfig, make_trajectory

BACKGROUND_RGB = (70, 72, 80)


@dataclass
class ScenarioConfig:
    """Everything that defines a recording besides the scene. Defaults are small (for tests)."""

    resolution: str = "qvga"
    frames: int = 20                   # rendered frames, spread evenly; 0 = every decimate-th
    decimate: int = 1                  # render every n-th trajectory sample
    seed: int = 0                      # the recording: per-frame noise, calibration error
    # The camera: seeds its fixed depth error, shared by every recording of one device (two
    # recordings from one pose then differ by the per-frame noise only, as real captures do).
    device_seed: int = 0
    target_rack: str = ""              # rack the trajectory is built around; "" = first rack
    calibration_error: bool = True
    trajectory: TrajectoryConfig = field(default_factory=TrajectoryConfig)
    noise: DepthNoiseConfig = field(default_factory=DepthNoiseConfig)
    calibration: CalibrationErrorConfig = field(default_factory=CalibrationErrorConfig)
    robot: RobotFrames = field(default_factory=RobotFrames)

    def validate(self):
        """Raise ValueError on bad counts or any bad sub-config."""
        if self.frames < 0 or self.decimate < 1:
            raise ValueError("frames must be >= 0 and decimate >= 1")
        CameraConfig.for_resolution(self.resolution)
        self.trajectory.validate()
        self.noise.validate()
        self.calibration.validate()
        return self


@dataclass
class Frame:
    """One rendered frame: time from start [s], 16UC1 depth [mm], rgb8 image, true camera pose."""

    t_s: float
    depth_mm: np.ndarray
    rgb: np.ndarray
    world_from_optical: np.ndarray


class Scenario:
    """Trajectory samples (for tf) and the frames rendered at a subset of them."""

    def __init__(self, scene, cfg):
        """Raises ValueError for a bad config or a scene without the target rack."""
        self.scene, self.cfg = scene, cfg.validate()
        self.camera = CameraConfig.for_resolution(cfg.resolution)
        rack = self._target_rack()
        self.samples = make_trajectory(cfg.trajectory, rack, cfg.robot,
                                       cfg.trajectory.aisle_x_range_m or self._aisle_extent(rack))
        ticks = np.arange(0, len(self.samples), cfg.decimate)
        if 0 < cfg.frames < len(ticks):
            ticks = ticks[np.round(np.linspace(0, len(ticks) - 1, cfg.frames)).astype(int)]
        self.frame_indices = [int(k) for k in ticks]
        self._primitives = scene.primitives()
        self._colours = np.array([p.colour for p in self._primitives] + [BACKGROUND_RGB],
                                 dtype=float)
        self._metal = np.array([p.material == "metal" for p in self._primitives] + [False])
        self._rng = np.random.default_rng([cfg.seed, 2])
        calib_rng = np.random.default_rng([cfg.seed, 1])
        offset, self.calib_translation_m, self.calib_rpy_deg = sample_calibration_error(
            cfg.calibration, calib_rng)
        if not cfg.calibration_error:
            offset, self.calib_translation_m, self.calib_rpy_deg = np.eye(4), np.zeros(3), \
                np.zeros(3)
        self.calibration_offset = offset
        self._rays = pixel_rays(self.camera)   # the same for every frame: the camera does not change
        noise = cfg.noise
        self.fixed_depth_error = None
        if noise.axial_a_m > 0 or noise.axial_b_per_m > 0:
            self.fixed_depth_error = fixed_depth_error(
                noise, (self.camera.height_px, self.camera.width_px),
                np.random.default_rng([cfg.device_seed, 3]))

    def _target_rack(self):
        racks = [o for o in self.scene.objects if o.type == "rack"]
        if self.cfg.target_rack:
            racks = [o for o in racks if o.id == self.cfg.target_rack]
        if not racks:
            raise ValueError(f"scene has no rack {self.cfg.target_rack or ''} to build the "
                             "trajectory around")
        return racks[0]

    def _aisle_extent(self, rack):
        """x range (rack frame) covering every rack of the scene, plus 1 m each side."""
        xs = []
        for o in self.scene.objects:
            if o.type == "rack":
                gt = o.ground_truth()["aabb"]
                for c in (gt["min"], gt["max"]):
                    xs.append((invert_transform(rack.pose) @ np.array(c + [1.0]))[0])
        return min(xs) - 1.0, max(xs) + 1.0

    def nominal_world_from_optical(self, sample):
        """Camera pose the tf tree claims (without the calibration error)."""
        static = self.cfg.robot.static_transforms()
        return (sample.world_from_base @ static[0][2] @ sample.arm_base_from_ee
                @ self.cfg.robot.ee_from_optical())

    def render(self, sample):
        """Render the frame at a trajectory sample with noise and the calibration error."""
        true_pose = self.nominal_world_from_optical(sample) @ self.calibration_offset
        shape = (self.camera.height_px, self.camera.width_px)
        # Moving objects stand where they are at this sample; the primitive order (and so the
        # colour and material tables) is the same at every time.
        prims = self.scene.primitives_at(sample.t_s)
        hits = cast_rays(prims, true_pose, self._rays, self.camera)
        # Lateral noise on depth-edge pixels only: cast those again along jittered rays.
        band = jitter_band(self.cfg.noise, hits.depth_m)
        jitter = None if band is None else lateral_jitter(self.cfg.noise, shape, self._rng, band)
        if jitter is not None:
            hits = recast_pixels(prims, true_pose, pixel_rays(self.camera, jitter),
                                 self.camera, band, hits)
        depth = apply_depth_noise(self.cfg.noise, self.camera, hits, self._metal[hits.index],
                                  self._rng, self.fixed_depth_error)
        return Frame(sample.t_s, depth_to_mm(depth), self._shade(hits), true_pose)

    def _shade(self, hits):
        """Flat colour per object, Lambert-like shading by incidence, a little sensor noise."""
        base = self._colours[hits.index]
        shade = np.where(hits.index >= 0, 0.35 + 0.65 * hits.cos_incidence, 1.0)
        noise = self._rng.standard_normal(base.shape, dtype=np.float32)
        rgb = base * shade[..., None] + 2.0 * noise
        return np.clip(rgb, 0, 255).astype(np.uint8)

    def frames(self):
        """Generator of rendered frames, in time order."""
        for k in self.frame_indices:
            yield self.render(self.samples[k])

    def ground_truth(self, scene_path=""):
        """Ground-truth dict (see README "Ground-truth YAML")."""
        return {
            "frame_id": self.scene.frame_id, "scene": str(scene_path), "seed": self.cfg.seed,
            "device_seed": self.cfg.device_seed,
            "calibration_error": {
                "translation_m": [float(v) for v in self.calib_translation_m],
                "rpy_deg": [float(v) for v in self.calib_rpy_deg]},
            "objects": self.scene.ground_truth(),
        }


def calibration_rpy_deg(offset):
    """Roll, pitch, yaw [deg] of a calibration offset (for logs)."""
    return np.degrees(rpy_from_matrix(offset[:3, :3]))
