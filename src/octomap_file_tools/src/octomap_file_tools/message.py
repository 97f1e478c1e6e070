"""octomap_compat_msgs/Octomap <-> Octree. No rospy: usable in tests without a master."""
from array import array

from octomap_compat_msgs.msg import Octomap

from octomap_file_tools.octree_file import Octree, make_octree


def octree_from_message(msg: Octomap) -> Octree:
    """Validate a message's tree. :raises OctreeFileError: if its data does not parse."""
    # rospy hands int8[] over as a tuple of ints; array('b') turns it back into the raw bytes.
    body = array("b", msg.data).tobytes()
    return make_octree(msg.id, msg.resolution, bool(msg.binary), body)


def message_from_octree(tree: Octree, frame_id: str, stamp) -> Octomap:
    """An Octomap message carrying `tree`, stamped `stamp` in `frame_id`."""
    msg = Octomap()
    msg.header.frame_id = frame_id
    msg.header.stamp = stamp
    msg.binary = tree.binary
    msg.id = tree.tree_id
    msg.resolution = tree.resolution
    msg.data = array("b", tree.body)
    return msg
