#include "spatial_change_detection/builder/builder_diagnostics.h"

#include <diagnostic_msgs/DiagnosticStatus.h>
#include <diagnostic_msgs/KeyValue.h>

namespace spatial_change_detection
{
namespace
{
diagnostic_msgs::KeyValue keyValue(const std::string& key, const std::string& value)
{
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  return kv;
}
}  // namespace

diagnostic_msgs::DiagnosticArray builderDiagnostics(const std::string& name, const BuilderCounters& now,
                                                    const BuilderCounters& previous, const ros::Time& stamp)
{
  diagnostic_msgs::DiagnosticStatus status;
  status.name = name;
  status.hardware_id = "octree";
  // Counters restart with the node only: a smaller value than before is a restart, not a loss.
  const std::size_t lost_dropped = now.dropped >= previous.dropped ? now.dropped - previous.dropped : now.dropped;
  const std::size_t lost_refused = now.refused >= previous.refused ? now.refused - previous.refused : now.refused;
  if (lost_dropped + lost_refused > 0)
  {
    status.level = diagnostic_msgs::DiagnosticStatus::WARN;
    status.message = std::to_string(lost_dropped) + " cloud(s) dropped (no transform), " + std::to_string(lost_refused) +
                     " refused (pose jump) since the last status";
  }
  else
  {
    status.level = diagnostic_msgs::DiagnosticStatus::OK;
    status.message = "integrating";
  }
  status.values = { keyValue("integrated", std::to_string(now.integrated)),
                    keyValue("dropped", std::to_string(now.dropped)),
                    keyValue("refused", std::to_string(now.refused)),
                    keyValue("tree_nodes", std::to_string(now.tree_nodes)),
                    keyValue("resolution_m", std::to_string(now.resolution_m)) };
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = stamp;
  array.status.push_back(status);
  return array;
}
}  // namespace spatial_change_detection
