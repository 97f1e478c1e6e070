#pragma once
/**
 * @file builder_diagnostics.h
 * @brief The builder's health as a diagnostic_msgs status on /diagnostics (what rqt_runtime_monitor
 *        and robot monitors read): clouds integrated, dropped for want of tf, refused for an
 *        implausible pose jump, and the map's size.
 */
#include <cstddef>
#include <string>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/time.h>

namespace spatial_change_detection
{
struct BuilderCounters
{
  std::size_t integrated = 0;
  std::size_t dropped = 0;
  std::size_t refused = 0;
  std::size_t tree_nodes = 0;
  double resolution_m = 0.0;
};

/**
 * One status named `name`. WARN when clouds were dropped or refused since `previous` (the counters
 * of the last status), else OK; the message says how many.
 */
diagnostic_msgs::DiagnosticArray builderDiagnostics(const std::string& name, const BuilderCounters& now,
                                                    const BuilderCounters& previous, const ros::Time& stamp);
}  // namespace spatial_change_detection
