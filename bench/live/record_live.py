#!/usr/bin/env python3
"""Records a live pass on simulated time: each World Model update with the time it arrived, and
each detector cycle's time, until the bag's clock has passed --until-s (bag time) or has stood still
for --settle-s (the bag ended), or --wall-timeout-s.

Usage: record_live.py --until-s T --out live.json   (ROS_MASTER_URI of the live chain; use_sim_time)
"""
import argparse
import json
import sys
import time

import rospy
from std_msgs.msg import Float64, String


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--until-s", type=float, required=True, help="stop when the clock passes this bag time [s]")
    p.add_argument("--wall-timeout-s", type=float, default=300.0, help="stop after this long anyway [s]")
    p.add_argument("--settle-s", type=float, default=4.0, help="stop once the clock stood still this long [s]")
    p.add_argument("--out", required=True)
    args = p.parse_args(rospy.myargv()[1:])
    rospy.init_node("live_recorder")
    updates, cycles, inputs = [], [], []
    rospy.Subscriber("/world_model_updates", String,
                     lambda m: updates.append({"received_s": rospy.get_time(), "doc": json.loads(m.data)}),
                     queue_size=100)
    rospy.Subscriber("/detector/cycle_time_s", Float64,
                     lambda m: cycles.append({"received_s": rospy.get_time(), "cycle_s": m.data}), queue_size=100)
    # Decoding the target map or applying its deltas, per cycle (detectors before it: none).
    rospy.Subscriber("/detector/input_time_s", Float64, lambda m: inputs.append(m.data), queue_size=100)
    start = last_tick = time.time()
    clock = 0.0
    while not rospy.is_shutdown() and time.time() - start < args.wall_timeout_s:
        now = rospy.get_time()
        if now != clock:
            clock, last_tick = now, time.time()
        # The clock stops with the bag: then give the chain a few seconds to report the end.
        if now > args.until_s or (clock > 0 and time.time() - last_tick > args.settle_s):
            break
        time.sleep(0.05)
    with open(args.out, "w") as f:
        json.dump({"updates": updates, "cycles": cycles, "inputs_s": inputs, "clock_end_s": rospy.get_time()}, f)
    print("recorded %d updates, %d cycles" % (len(updates), len(cycles)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
