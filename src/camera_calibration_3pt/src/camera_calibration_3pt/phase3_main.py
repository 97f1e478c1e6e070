"""Phase 3: solve ee_link -> camera_link from the phase 1 and phase 2 files and write the calibration.

    rosrun camera_calibration_3pt phase3_solve --tool-points T.yaml --camera-points C.yaml -o calibration.yaml
"""
import argparse
import sys

from scd_common.rotations import rpy_from_matrix

from .files import CameraPoints, Calibration, FileFormatError, ToolPoints
from .solver import DegenerateError, solve_ee_to_camera


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tool-points", required=True, help="phase 1 YAML (world frame)")
    parser.add_argument("--camera-points", required=True, help="phase 2 YAML (camera frame + arm poses)")
    parser.add_argument("-o", "--output", required=True, help="calibration YAML to write")
    parser.add_argument("--min-point-distance-m", type=float, default=0.05, help="refuse closer points [m]")
    parser.add_argument("--min-line-distance-m", type=float, default=0.02, help="refuse collinear points [m]")
    return parser.parse_args(argv)


def run(args, out=sys.stdout) -> Calibration:
    """Solve and write; returns the calibration.

    Raises:
        FileFormatError: an input file is malformed, or frames/counts disagree.
        DegenerateError: the points cannot define a transform.
    """
    tool = ToolPoints.load(args.tool_points)
    camera = CameraPoints.load(args.camera_points)
    if tool.world_frame != camera.world_frame:
        raise FileFormatError(f"world frames differ: {tool.world_frame} (phase 1) vs {camera.world_frame} (phase 2)")
    result = solve_ee_to_camera(tool.points, camera.ee_poses, camera.camera,
                                args.min_point_distance_m, args.min_line_distance_m)
    calibration = Calibration.from_result(result, camera.ee_frame, camera.camera_frame)
    calibration.save(args.output)
    rpy = rpy_from_matrix(result.pose.matrix())
    print(f"{camera.ee_frame} -> {camera.camera_frame}: translation {[round(v, 4) for v in result.pose.translation]} m,"
          f" rpy {[round(v, 4) for v in rpy]} rad", file=out)
    print("residuals [mm]: " + ", ".join(f"{r:.2f}" for r in result.residuals_mm)
          + f"; rms {result.rms_residual_mm:.2f} mm", file=out)
    print(f"wrote {args.output}", file=out)
    return calibration


def main(argv=None) -> int:
    try:
        import rospy
        argv = rospy.myargv(argv if argv is not None else sys.argv)[1:]
    except ImportError:
        argv = (argv if argv is not None else sys.argv)[1:]
    args = parse_args(argv)
    try:
        run(args)
    except (FileFormatError, DegenerateError) as err:
        print(f"phase3_solve: error: {err}", file=sys.stderr)
        return 1
    return 0
