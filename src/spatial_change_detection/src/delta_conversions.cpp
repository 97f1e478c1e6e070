#include "spatial_change_detection/delta_conversions.h"

#include <cstdint>

namespace spatial_change_detection
{
void deltaToMsg(const OctreeDelta& delta, scd_msgs::OctomapDelta* msg)
{
  msg->cell_depth = static_cast<std::uint8_t>(delta.cell_depth);
  msg->keys.clear();
  msg->keys.reserve(3 * delta.keys.size());
  for (const octomap::OcTreeKey& k : delta.keys)
    msg->keys.insert(msg->keys.end(), { k[0], k[1], k[2] });
  msg->depths = delta.depths;
  msg->node_counts = delta.node_counts;
  msg->log_odds = delta.log_odds;
  msg->child_masks = delta.child_masks;
}

bool msgToDelta(const scd_msgs::OctomapDelta& msg, OctreeDelta* delta, std::string* error)
{
  if (msg.keys.size() != 3 * msg.depths.size())
  {
    *error = "octree delta refused: " + std::to_string(msg.keys.size()) + " key components for " +
             std::to_string(msg.depths.size()) + " entries (3 each)";
    return false;
  }
  delta->cell_depth = msg.cell_depth;
  delta->keys.clear();
  delta->keys.reserve(msg.depths.size());
  for (std::size_t i = 0; i < msg.keys.size(); i += 3)
    delta->keys.emplace_back(msg.keys[i], msg.keys[i + 1], msg.keys[i + 2]);
  delta->depths = msg.depths;
  delta->node_counts = msg.node_counts;
  delta->log_odds = msg.log_odds;
  delta->child_masks = msg.child_masks;
  return true;
}

}  // namespace spatial_change_detection
