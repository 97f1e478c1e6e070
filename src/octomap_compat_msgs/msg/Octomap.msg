# An OctoMap octree, serialised. Field for field the same as octomap_msgs/Octomap, so the MD5 sum
# (9a45536b45c5e409cd49f04bb2d9999f) matches and peers using the real octomap_msgs interoperate.

Header header

# true: the body of a .bt file (free/occupied only, OcTree::writeBinaryData);
# false: the body of a .ot file (full node data, AbstractOcTree::writeData)
bool binary

# The octree class name as liboctomap registers it, e.g. "OcTree" or "ColorOcTree"
string id

# Edge length of the smallest leaves [m]
float64 resolution

# The serialised tree body
int8[] data
