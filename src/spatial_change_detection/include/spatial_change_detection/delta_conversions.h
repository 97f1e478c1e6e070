/**
 * @file delta_conversions.h
 * @brief scd_core OctreeDelta <-> scd_msgs/OctomapDelta (the builder's octomap_delta topic).
 */
#ifndef SPATIAL_CHANGE_DETECTION_DELTA_CONVERSIONS_H
#define SPATIAL_CHANGE_DETECTION_DELTA_CONVERSIONS_H

#include <string>

#include <scd_msgs/OctomapDelta.h>

#include "scd_core/octree_delta.h"

namespace spatial_change_detection
{
/// Fills the node arrays of `msg` (not `msg->changes`) from `delta`.
void deltaToMsg(const OctreeDelta& delta, scd_msgs::OctomapDelta* msg);

/**
 * The node arrays of `msg` as an OctreeDelta.
 * @return false and *error if `keys` does not hold three keys per entry (applyDelta() checks the rest)
 */
bool msgToDelta(const scd_msgs::OctomapDelta& msg, OctreeDelta* delta, std::string* error);

}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_DELTA_CONVERSIONS_H
