"""Camera trajectories: the dissertation's arm sweep in front of a rack and an aisle pass.

A trajectory is sampled at rate_hz; each sample gives world <- base_link and arm_base_link <-
ee_link (the two moving transforms of the tf tree). The fixed part of the tree
(base_link -> arm_base_link, ee_link -> camera_link -> optical frames) is in ``RobotFrames``.
The camera looks along ee_link's x axis (UR convention: x out of the tool flange).
"""
from dataclasses import dataclass, field, replace

import numpy as np
from scd_common.rotations import invert_transform, make_transform, matrix_from_rpy

from .geometry import look_at_optical

# camera_link (x fwd, z up) -> *_optical_frame (z fwd, x right, y down), as openni2_launch has.
OPTICAL_FROM_LINK_RPY = (-np.pi / 2, 0.0, -np.pi / 2)


@dataclass
class RobotFrames:
    """Names and fixed transforms of the tf tree, REP 103/105, OpenNI2 camera frame names."""

    world: str = "world"
    base: str = "base_link"
    arm_base: str = "arm_base_link"
    ee: str = "ee_link"
    camera: str = "camera"             # prefix: camera_link, camera_rgb_optical_frame, ...
    arm_mount_height_m: float = 0.7    # base_link -> arm_base_link, arm on top of the base
    camera_on_tool_m: tuple = (0.04, 0.0, 0.03)   # ee_link -> camera_link
    depth_from_rgb_y_m: float = 0.025  # camera_rgb_frame y - camera_depth_frame y

    def prefixed(self, robot):
        """The same frames of robot ``robot`` of a fleet: ``robot/base_link``, ...,
        ``robot/camera_link`` (one tf tree under one master needs unique names); world is shared."""
        if not robot:
            return self
        return replace(self, base=f"{robot}/{self.base}", arm_base=f"{robot}/{self.arm_base}",
                       ee=f"{robot}/{self.ee}", camera=f"{robot}/{self.camera}")

    @property
    def rgb_optical(self):
        """Frame of the RGB and registered depth images."""
        return f"{self.camera}_rgb_optical_frame"

    def static_transforms(self):
        """[(parent, child, 4x4)] of the fixed transforms."""
        c = self.camera
        optical = make_transform(matrix_from_rpy(OPTICAL_FROM_LINK_RPY))
        return [
            (self.base, self.arm_base, make_transform(translation=[0, 0, self.arm_mount_height_m])),
            (self.ee, f"{c}_link", make_transform(translation=self.camera_on_tool_m)),
            (f"{c}_link", f"{c}_rgb_frame", make_transform(translation=[0, -0.045, 0])),
            (f"{c}_rgb_frame", self.rgb_optical, optical),
            (f"{c}_link", f"{c}_depth_frame",
             make_transform(translation=[0, -0.045 + self.depth_from_rgb_y_m, 0])),
            (f"{c}_depth_frame", f"{c}_depth_optical_frame", optical),
        ]

    def ee_from_optical(self):
        """ee_link <- camera_rgb_optical_frame (product of the fixed chain)."""
        t = self.static_transforms()
        return t[1][2] @ t[2][2] @ t[3][2]


@dataclass
class TrajectoryConfig:
    """Shape and timing of a trajectory. duration_s <= 0 means the kind's default."""

    kind: str = "arm"
    rate_hz: float = 30.0
    duration_s: float = 0.0
    standoff_m: float = 1.3            # camera distance in front of the rack's picking face
    aisle_speed_mps: float = 0.3
    camera_height_m: float = 1.1       # aisle pass only
    #: aisle pass only: (x_min, x_max) [m] in the rack frame to drive; () = every rack + 1 m each
    #: side. A fleet's robots cover overlapping parts of one aisle this way.
    aisle_x_range_m: tuple = ()
    sweep_rows_m: list = field(default_factory=lambda: [1.6, 1.05, 0.55])   # arm sweep heights
    sweep_width_frac: float = 0.35     # arm sweep: x extent as a fraction of the rack length

    def validate(self):
        """Raise ValueError on an unknown kind or non-positive rate/standoff."""
        if self.kind not in ("arm", "aisle"):
            raise ValueError(f"trajectory kind must be 'arm' or 'aisle', got {self.kind!r}")
        if self.rate_hz <= 0 or self.standoff_m <= 0 or self.aisle_speed_mps <= 0:
            raise ValueError("trajectory rate_hz, standoff_m and aisle_speed_mps must be > 0")
        if self.aisle_x_range_m and not (len(self.aisle_x_range_m) == 2
                                         and self.aisle_x_range_m[0] < self.aisle_x_range_m[1]):
            raise ValueError(f"aisle x range must be X_MIN,X_MAX with X_MIN < X_MAX, got "
                             f"{self.aisle_x_range_m!r}")
        return self


@dataclass
class TrajectorySample:
    """One tf sample: time from the start [s] and the moving transforms (4x4)."""

    t_s: float
    world_from_base: np.ndarray
    arm_base_from_ee: np.ndarray


def _smooth(s):
    """Smoothstep on [0, 1]: zero velocity at both ends of each segment."""
    return s * s * (3 - 2 * s)


def _interpolate(waypoints, s):
    """Point at s in [0, 1] along a polyline of waypoints, smoothstepped per segment."""
    n = len(waypoints) - 1
    k = min(int(s * n), n - 1)
    a = _smooth(s * n - k)
    return (1 - a) * waypoints[k] + a * waypoints[k + 1]


def arm_sweep(cfg, rack, frames):
    """Serpentine sweep of the camera over the rack face, rows top to bottom (~90 s default).

    rack: scene.SceneObject of type rack. The robot base stands still in front of the rack.
    """
    duration = cfg.duration_s if cfg.duration_s > 0 else 90.0
    geo = rack.rack
    front_y = -geo.depth_m / 2 - cfg.standoff_m
    half_w = cfg.sweep_width_frac * geo.length_m
    cams, targets = [], []
    for row, z in enumerate(cfg.sweep_rows_m):
        xs = (-half_w, half_w) if row % 2 == 0 else (half_w, -half_w)
        for x in xs:
            cams.append([x, front_y, z])
            # Look slightly inwards and at mid-shelf height so the rows overlap.
            targets.append([0.4 * x, 0.0, 0.5 * z + 0.35])
    cams, targets = np.array(cams), np.array(targets)
    base_local = make_transform(matrix_from_rpy((0, 0, np.pi / 2)), [0, front_y - 0.35, 0])
    world_from_base = rack.pose @ base_local
    return _samples(cfg, duration, frames, world_from_base,
                    lambda s: rack.pose @ look_at_optical(_interpolate(cams, s),
                                                          _interpolate(targets, s)))


def aisle_pass(cfg, rack, frames, x_extent_m=None):
    """Drive along the rack's x axis, camera looking sideways (-y -> +y) at the racks.

    x_extent_m: (x_min, x_max) in the rack frame to cover (default: the rack plus 1 m each side).
    """
    geo = rack.rack
    x0, x1 = x_extent_m or (-geo.length_m / 2 - 1.0, geo.length_m / 2 + 1.0)
    duration = cfg.duration_s if cfg.duration_s > 0 else (x1 - x0) / cfg.aisle_speed_mps
    y = -geo.depth_m / 2 - cfg.standoff_m
    z = cfg.camera_height_m
    look_down = 0.25   # [m] drop of the view ray over the standoff, to see the lower shelf too

    def world_from_base_at(s):
        x = x0 + (x1 - x0) * s
        return rack.pose @ make_transform(translation=[x, y, 0])

    def world_from_optical_at(s):
        base = world_from_base_at(s)
        cam = base @ np.array([0, 0, z, 1.0])
        target = base @ np.array([0, cfg.standoff_m, z - look_down, 1.0])
        return look_at_optical(cam[:3], target[:3])

    return _samples(cfg, duration, frames, world_from_base_at, world_from_optical_at)


def _samples(cfg, duration, frames, world_from_base, world_from_optical_at):
    """Sample at rate_hz; arm_base <- ee follows from the wanted optical pose."""
    n = max(int(round(duration * cfg.rate_hz)) + 1, 2)
    ee_from_optical = frames.ee_from_optical()
    base_from_arm = frames.static_transforms()[0][2]
    out = []
    for k in range(n):
        s = k / (n - 1)
        wb = world_from_base(s) if callable(world_from_base) else world_from_base
        world_from_ee = world_from_optical_at(s) @ invert_transform(ee_from_optical)
        arm_from_ee = invert_transform(wb @ base_from_arm) @ world_from_ee
        out.append(TrajectorySample(k / cfg.rate_hz, wb, arm_from_ee))
    return out


def make_trajectory(cfg, rack, frames, x_extent_m=None):
    """Samples of the configured trajectory kind around rack. Raises ValueError on bad cfg."""
    cfg.validate()
    if cfg.kind == "arm":
        return arm_sweep(cfg, rack, frames)
    return aisle_pass(cfg, rack, frames, x_extent_m)
