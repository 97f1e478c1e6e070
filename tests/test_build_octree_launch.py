"""launch/build_octree.launch hands loop and start_delay_s to the rosbag play node (a soak replays
one bag for hours), as roslaunch itself resolves the file (its Python API, no master)."""
import os
import shlex

import pytest
import roslaunch.config

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LAUNCH = os.path.join(ROOT, "launch", "build_octree.launch")


def player_args(*args):
    """rosbag play's command-line arguments after roslaunch resolved the file with args."""
    config = roslaunch.config.load_config_default([(LAUNCH, ["bag:=/tmp/rec.bag"] + list(args))], None)
    players = [n for n in config.nodes if (n.package, n.type) == ("rosbag", "play")]
    assert len(players) == 1, [(n.package, n.type) for n in config.nodes]
    return shlex.split(players[0].args)


def delay_s(tokens):
    for flag in ("-d", "--delay"):
        if flag in tokens:
            return float(tokens[tokens.index(flag) + 1])
    raise AssertionError("no --delay in %s" % tokens)


def test_defaults_play_once_after_two_seconds():
    tokens = player_args()
    assert "--loop" not in tokens and "-l" not in tokens
    assert delay_s(tokens) == 2.0
    assert tokens[-1] == "/tmp/rec.bag"


@pytest.mark.parametrize("loop, looped", [("true", True), ("false", False)])
def test_loop_and_start_delay_reach_rosbag_play(loop, looped):
    tokens = player_args("loop:=" + loop, "start_delay_s:=5.5")
    assert ("--loop" in tokens) == looped
    assert delay_s(tokens) == 5.5
    assert "--clock" in tokens  # the builder still runs on the bag's time
