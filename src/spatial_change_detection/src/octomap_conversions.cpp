#include "spatial_change_detection/octomap_conversions.h"

#include "scd_core/octree_io.h"

namespace spatial_change_detection
{
std::unique_ptr<octomap::AbstractOcTree> msgToTree(const octomap_compat_msgs::Octomap& msg, std::string* error)
{
  // int8[] arrives as std::vector<int8_t>; its bytes are the serialised body as is.
  const auto* bytes = reinterpret_cast<const char*>(msg.data.data());
  return decodeTree(msg.id, msg.resolution, msg.binary, bytes, msg.data.size(), error);
}

std::unique_ptr<octomap::OcTree> msgToOcTree(const octomap_compat_msgs::Octomap& msg, std::string* error)
{
  std::unique_ptr<octomap::AbstractOcTree> tree = msgToTree(msg, error);
  if (!tree)
    return nullptr;
  return toOcTree(std::move(tree), error);
}

bool treeToMsg(const octomap::AbstractOcTree& tree, bool binary, octomap_compat_msgs::Octomap* msg,
               std::string* error)
{
  std::string bytes;
  if (!encodeTree(tree, binary, &bytes, error))
    return false;
  msg->binary = binary;
  msg->id = tree.getTreeType();
  msg->resolution = tree.getResolution();
  msg->data.assign(bytes.begin(), bytes.end());
  return true;
}

}  // namespace spatial_change_detection
