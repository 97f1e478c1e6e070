/**
 * @file master_reconnect.h
 * @brief Re-registers a roscpp node's topics and services with a restarted roscore.
 *
 * ROS 1 nodes register with the master once, at advertise/subscribe time; a roscore restarted
 * mid-run knows none of them, so no new connection is ever made (running TCP links survive).
 * MasterReconnect polls the master and, when it is up but does not know this node, registers
 * every publication, subscription and service again and hands the subscriptions their
 * publishers. Parameters are not restored (the new master has only what its launch set).
 */
#ifndef SPATIAL_CHANGE_DETECTION_MASTER_RECONNECT_H
#define SPATIAL_CHANGE_DETECTION_MASTER_RECONNECT_H

#include <map>
#include <string>

#include <ros/ros.h>

namespace spatial_change_detection
{
class MasterReconnect
{
public:
  /** @param period_s how often the master is checked [s] (wall time: sim time stops with it). */
  explicit MasterReconnect(ros::NodeHandle nh, double period_s = 1.0);

  /** Times this node registered itself again with a new master. */
  int reconnections() const { return reconnections_; }

private:
  void check(const ros::WallTimerEvent&);
  void rememberServices();
  bool registerAgain();

  ros::WallTimer timer_;
  std::map<std::string, std::string> services_;  // name -> rosrpc URI, as the last master had them
  int reconnections_ = 0;
  int checks_ = 0;
};

}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_MASTER_RECONNECT_H
