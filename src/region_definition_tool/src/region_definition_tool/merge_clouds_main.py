"""merge_clouds: one voxel-filtered world-frame cloud from a bag, as PCD and a latched topic.

    rosrun region_definition_tool merge_clouds BAG [-o merged.pcd] [--voxel-size-m 0.02] ...
    rosrun region_definition_tool merge_clouds --pcd merged.pcd       # only publish a saved cloud
"""
import argparse
from dataclasses import dataclass
import math
import sys
from typing import List, Optional

import numpy as np


@dataclass
class MergeConfig:
    """Parameters of one merge run."""

    bag: str = ""
    output: str = "merged.pcd"
    voxel_size_m: float = 0.02       # edge of the voxel-grid filter [m]
    target_frame: str = "world"
    pixel_stride: int = 4            # keep every n-th depth pixel row/column
    max_range_m: float = 4.0         # drop points farther from the sensor [m]
    ascii: bool = False              # PCD encoding
    cloud_topics: Optional[List[str]] = None   # None: every PointCloud2 topic
    depth_topics: Optional[List[str]] = None   # None: every depth Image topic with camera_info

    def validate(self) -> None:
        """Raise ValueError with a clear message on a bad value."""
        if not self.voxel_size_m > 0.0:
            raise ValueError(f"voxel_size_m must be > 0, got {self.voxel_size_m}")
        if self.pixel_stride < 1:
            raise ValueError(f"pixel_stride must be >= 1, got {self.pixel_stride}")
        if not self.max_range_m > 0.0:
            raise ValueError(f"max_range_m must be > 0, got {self.max_range_m}")
        if not self.target_frame:
            raise ValueError("target_frame must not be empty")


def parse_args(argv) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bag", nargs="?", help="input bag (PointCloud2 and/or depth images + /tf)")
    parser.add_argument("-o", "--output", default="merged.pcd", help="output PCD file")
    parser.add_argument("--pcd", help="skip merging: load this PCD and publish it")
    parser.add_argument("--voxel-size-m", type=float, default=0.02, help="voxel filter edge [m]")
    parser.add_argument("--target-frame", default="world", help="frame of the merged cloud")
    parser.add_argument("--pixel-stride", type=int, default=4, help="use every n-th depth pixel")
    parser.add_argument("--max-range-m", type=float, default=4.0, help="max sensor range used [m]")
    parser.add_argument("--ascii", action="store_true", help="write an ascii PCD (default binary)")
    parser.add_argument("--cloud-topic", action="append", dest="cloud_topics", help="PointCloud2 topic (repeatable)")
    parser.add_argument("--depth-topic", action="append", dest="depth_topics", help="depth Image topic (repeatable)")
    parser.add_argument("--no-publish", action="store_true", help="write the PCD and exit")
    parser.add_argument("--topic", default="merged_cloud", help="latched output topic (relative)")
    args = parser.parse_args(argv)
    if not args.bag and not args.pcd:
        parser.error("give a BAG to merge or --pcd FILE to publish")
    return args


def merge(config: MergeConfig, out=sys.stderr) -> np.ndarray:
    """Merge the bag's clouds into one filtered cloud, write the PCD, return the points.

    Raises:
        ValueError: bad config, or no message of the bag could be used (with the reasons).
    """
    import rosbag
    from scd_common.pcd import write_pcd
    from scd_common.progress import progress

    from .bag_clouds import Stats, iter_world_points, load_tf, select_topics
    from .cloud_math import VoxelAccumulator

    config.validate()
    stats = Stats()
    grid = VoxelAccumulator(config.voxel_size_m)
    with rosbag.Bag(config.bag) as bag:
        clouds, depths = select_topics(bag, config.cloud_topics, config.depth_topics)
        if not clouds and not depths:
            raise ValueError(f"{config.bag}: no PointCloud2 or depth image topics")
        total = sum(bag.get_message_count(t) for t in clouds + depths)
        buffer = load_tf(bag)
        bar = progress(total, "merging", unit="msg", stream=out)
        for points in iter_world_points(bag, buffer, config.target_frame, clouds, depths, stats,
                                        config.pixel_stride, config.max_range_m, bar.update):
            grid.add(points)
            bar.set_postfix(points=len(grid))
        bar.close()
    _report(stats, grid, out)
    if stats.used == 0:
        raise ValueError(f"{config.bag}: no message could be used: {'; '.join(stats.errors)}")
    points = grid.points()
    write_pcd(config.output, points, binary=not config.ascii)
    print(f"wrote {len(points)} points to {config.output}", file=out)
    return points


def _report(stats, grid, out):
    print(f"used {stats.used} messages, {grid.points_in} points -> {len(grid)} voxels; skipped: "
          f"{stats.no_tf} without tf, {stats.no_camera_info} without camera_info, "
          f"{stats.bad_message} malformed", file=out)
    for text in stats.errors:
        print(f"  skipped: {text}", file=out)


def config_from_args(args) -> MergeConfig:
    return MergeConfig(bag=args.bag or "", output=args.output, voxel_size_m=args.voxel_size_m,
                       target_frame=args.target_frame, pixel_stride=args.pixel_stride,
                       max_range_m=args.max_range_m if math.isfinite(args.max_range_m) else np.inf,
                       ascii=args.ascii, cloud_topics=args.cloud_topics, depth_topics=args.depth_topics)


def publish_latched(points: np.ndarray, frame_id: str, topic: str) -> None:
    """Publish ``points`` once on a latched topic and keep the node alive for late subscribers."""
    import rospy
    from std_msgs.msg import Header

    from .msg_conv import xyz_to_cloud

    pub = rospy.Publisher(topic, _cloud_type(), queue_size=1, latch=True)
    pub.publish(xyz_to_cloud(points, Header(frame_id=frame_id, stamp=rospy.Time.now())))
    rospy.loginfo("merge_clouds: %d points latched on %s (frame %s)", len(points), pub.resolved_name, frame_id)
    rospy.spin()


def _cloud_type():
    from sensor_msgs.msg import PointCloud2
    return PointCloud2


def main(argv=None) -> int:
    import rosbag
    import rospy
    from scd_common.pcd import PcdError, read_pcd_xyz

    args = parse_args(rospy.myargv(argv if argv is not None else sys.argv)[1:])
    try:
        if args.pcd:
            points = read_pcd_xyz(args.pcd)
        else:
            points = merge(config_from_args(args))
    except (ValueError, PcdError, OSError, rosbag.ROSBagException) as err:
        print(f"merge_clouds: error: {err}", file=sys.stderr)
        return 1
    if not args.no_publish:
        rospy.init_node("merge_clouds")
        publish_latched(points, args.target_frame, args.topic)
    return 0
