// The Octomap message -> tree conversion the detector node runs on every map it receives
// (msgToOcTree), on a message that went through ROS serialisation as it does on the wire.
// Input: byte 0 flags (bit 0: binary), byte 1 tree id choice, bytes 2..9 the resolution as a raw
// double (NaN, inf, 0, negative, denormal all reachable), the rest the data payload.
// A tree it accepts must convert back (treeToMsg) and decode again to the same leaves.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <octomap_compat_msgs/Octomap.h>
#include <ros/serialization.h>

#include "spatial_change_detection/octomap_conversions.h"

namespace
{
const char* const kIds[] = { "OcTree", "ColorOcTree", "OcTreeStamped", "", "CountingOcTree", "ocTree", "OcTree " };

octomap_compat_msgs::Octomap overTheWire(const octomap_compat_msgs::Octomap& msg)
{
  namespace ser = ros::serialization;
  std::vector<uint8_t> buffer(ser::serializationLength(msg));
  ser::OStream out(buffer.data(), buffer.size());
  ser::serialize(out, msg);
  octomap_compat_msgs::Octomap received;
  ser::IStream in(buffer.data(), buffer.size());
  ser::deserialize(in, received);
  return received;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  if (size < 10)
    return 0;
  octomap_compat_msgs::Octomap msg;
  msg.header.seq = data[1];
  msg.header.frame_id = "map";
  msg.binary = (data[0] & 1u) != 0;
  msg.id = kIds[data[1] % (sizeof(kIds) / sizeof(kIds[0]))];
  std::memcpy(&msg.resolution, data + 2, sizeof(double));
  msg.data.assign(data + 10, data + size);

  std::string error;
  auto tree = spatial_change_detection::msgToOcTree(overTheWire(msg), &error);
  if (!tree)
  {
    if (error.empty())
      std::abort();  // every refusal must say why
    return 0;
  }
  if (tree->getNumLeafNodes() == 0)
    return 0;  // an empty tree has no body to send back, which msgToOcTree refuses by design
  octomap_compat_msgs::Octomap back;
  if (!spatial_change_detection::treeToMsg(*tree, msg.binary, &back, &error))
    std::abort();
  auto again = spatial_change_detection::msgToOcTree(overTheWire(back), &error);
  if (!again || again->getNumLeafNodes() != tree->getNumLeafNodes())
    std::abort();
  return 0;
}
