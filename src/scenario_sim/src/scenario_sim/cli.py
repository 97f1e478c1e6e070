"""make_scenario command line: scene YAML -> OpenNI2-layout rosbag + ground-truth YAML."""
import argparse
import os
import re
import sys
import time

import yaml

from .noise import DepthNoiseConfig
from .scenario import Scenario, ScenarioConfig
from .scene import SceneError, load_scene
from .trajectory import TrajectoryConfig


def build_parser():
    """Argument parser of make_scenario."""
    p = argparse.ArgumentParser(
        prog="make_scenario",
        description="Render a simulated RGB-D recording of a scene into a rosbag with the "
                    "OpenNI2 topic layout, plus <out>_truth.yaml with the objects' ground truth.")
    p.add_argument("scene", help="scene YAML (format: scenario_sim README)")
    p.add_argument("--trajectory", choices=("arm", "aisle"), default="arm",
                   help="arm: UR5 sweep in front of the rack; aisle: mobile robot pass")
    p.add_argument("--out", required=True, help="output bag path")
    p.add_argument("--truth", default="", help="ground-truth YAML path (default <out>_truth.yaml)")
    p.add_argument("--frames", type=int, default=20,
                   help="rendered frames spread over the trajectory; 0 = all (default 20)")
    p.add_argument("--decimate", type=int, default=1,
                   help="render every n-th 30 Hz trajectory sample (with --frames 0)")
    p.add_argument("--duration", type=float, default=0.0, metavar="SECONDS",
                   help="trajectory duration [s] (default: arm 90 s, aisle length / 0.3 m/s)")
    p.add_argument("--resolution", choices=("qvga", "vga"), default="qvga",
                   help="qvga 320x240 (default) or vga 640x480")
    p.add_argument("--seed", type=int, default=0, help="noise and calibration-error seed")
    p.add_argument("--device-seed", type=int, default=0,
                   help="seeds the camera's fixed depth error (same for every recording of one "
                        "camera; default 0)")
    p.add_argument("--rack", default="", help="rack id the trajectory is built around")
    p.add_argument("--aisle-range", default="", metavar="X_MIN,X_MAX",
                   help="aisle pass: x range to drive [m, rack frame] (default: every rack + 1 m "
                        "each side)")
    p.add_argument("--no-calibration-error", action="store_true",
                   help="render from exactly the pose tf claims")
    p.add_argument("--ideal", action="store_true", help="no sensor noise at all")
    p.add_argument("--robot", default="",
                   help="fleet robot id: camera topics under /ROBOT/camera/..., tf frames "
                        "ROBOT/base_link ... ROBOT/camera_rgb_optical_frame (world shared)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    return p


def config_from_args(args):
    """ScenarioConfig from parsed arguments (validated; raises ValueError)."""
    cfg = ScenarioConfig(
        resolution=args.resolution, frames=args.frames, decimate=args.decimate, seed=args.seed,
        device_seed=args.device_seed, target_rack=args.rack,
        calibration_error=not args.no_calibration_error,
        trajectory=TrajectoryConfig(kind=args.trajectory, duration_s=args.duration,
                                    aisle_x_range_m=_range(args.aisle_range)))
    if args.robot and not re.match(r"^[A-Za-z][A-Za-z0-9_]*$", args.robot):
        raise ValueError("--robot %r: a robot id is a ROS name (letters, digits, _)" % args.robot)
    cfg.robot = cfg.robot.prefixed(args.robot)
    if args.ideal:
        cfg.noise = DepthNoiseConfig.ideal()
    return cfg.validate()


def _range(text):
    if not text:
        return ()
    try:
        lo, hi = (float(v) for v in text.split(","))
    except ValueError:
        raise ValueError(f"--aisle-range {text!r}: expected X_MIN,X_MAX in metres") from None
    return (lo, hi)


def truth_path(bag_path, truth=""):
    """Ground-truth path: explicit, or the bag path with _truth.yaml instead of .bag."""
    return truth or os.path.splitext(bag_path)[0] + "_truth.yaml"


def main(argv=None):
    """Entry point; returns the process exit code (2 on bad input)."""
    args = build_parser().parse_args(argv)
    try:
        scenario = Scenario(load_scene(args.scene), config_from_args(args))
    except (SceneError, ValueError, OSError) as e:
        print(f"make_scenario: error: {e}", file=sys.stderr)
        return 2
    from scd_common.progress import progress

    from .bag_writer import write_bag   # ROS import only once the input is known to be good
    start = time.monotonic()
    # A bar on a terminal; a status line every few seconds in a log (roslaunch, CI).
    with progress(len(scenario.frame_indices), os.path.basename(args.out), unit="frame",
                  disable=args.quiet) as bar:
        n = write_bag(args.out, scenario, progress=bar.update, fleet_robot=args.robot)
    with open(truth_path(args.out, args.truth), "w") as f:
        yaml.safe_dump(scenario.ground_truth(args.scene), f, default_flow_style=None,
                       sort_keys=False)
    if not args.quiet:
        print(f"make_scenario: {n} frames ({scenario.camera.width_px}x"
              f"{scenario.camera.height_px}) in {time.monotonic() - start:.1f} s -> {args.out}, "
              f"{truth_path(args.out, args.truth)}")
    return 0
