"""The compat message is wire-identical to octomap_msgs/Octomap and carries trees unchanged."""
from io import BytesIO

import pytest
import rospy
from octomap_compat_msgs.msg import Octomap
from octomap_compat_msgs.srv import GetOctomap
from octomap_file_tools.message import message_from_octree, octree_from_message
from octomap_file_tools.octree_file import OctreeFileError, read_octree_file

OCTOMAP_MSGS_OCTOMAP_MD5 = "9a45536b45c5e409cd49f04bb2d9999f"


def test_md5_matches_octomap_msgs():
    assert Octomap._md5sum == OCTOMAP_MSGS_OCTOMAP_MD5


def test_get_octomap_service_response_embeds_the_same_message():
    assert GetOctomap._response_class._slot_types == ["octomap_compat_msgs/Octomap"]


@pytest.mark.parametrize("name", ["scene.bt", "scene.ot"])
def test_message_round_trip_through_serialisation_keeps_the_tree(fixtures, name):
    tree = read_octree_file(str(fixtures / name))
    buffer = BytesIO()
    message_from_octree(tree, "world", rospy.Time(3, 4)).serialize(buffer)
    received = Octomap().deserialize(buffer.getvalue())
    assert received.header.frame_id == "world"
    assert octree_from_message(received) == tree


def test_malformed_message_data_is_refused():
    msg = Octomap(binary=True, id="OcTree", resolution=0.05, data=[3, 0])
    with pytest.raises(OctreeFileError, match="truncated"):
        octree_from_message(msg)
