/**
 * @file octomap_conversions.h
 * @brief octomap_compat_msgs::Octomap <-> liboctomap trees (what octomap_msgs/conversions.h does,
 *        without octomap_msgs, and safe on malformed messages).
 */
#ifndef SPATIAL_CHANGE_DETECTION_OCTOMAP_CONVERSIONS_H
#define SPATIAL_CHANGE_DETECTION_OCTOMAP_CONVERSIONS_H

#include <memory>
#include <string>

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>
#include <octomap_compat_msgs/Octomap.h>

namespace spatial_change_detection
{
/**
 * Decodes a message into a new tree of the class named by msg.id (binary: any occupancy tree,
 * read with readBinaryData; full: AbstractOcTree::createTree(id, res) + readData).
 * @param error set on failure (may be null)
 * @return nullptr on an unknown/unsupported id, resolution <= 0 or NaN, empty or malformed data.
 *         Never throws, never crashes on garbage.
 */
std::unique_ptr<octomap::AbstractOcTree> msgToTree(const octomap_compat_msgs::Octomap& msg,
                                                   std::string* error = nullptr);

/**
 * msgToTree, then converted to a plain OcTree (ColorOcTree/OcTreeStamped keep only free/occupied).
 * @return nullptr with *error on any failure of msgToTree.
 */
std::unique_ptr<octomap::OcTree> msgToOcTree(const octomap_compat_msgs::Octomap& msg, std::string* error = nullptr);

/**
 * Fills msg.binary, msg.id, msg.resolution and msg.data from the tree; msg.header is left alone.
 * @param binary true: writeBinaryData (compact, free/occupied only); false: writeData (full).
 * @return false (and *error) if binary was requested for a tree without occupancy.
 */
bool treeToMsg(const octomap::AbstractOcTree& tree, bool binary, octomap_compat_msgs::Octomap* msg,
               std::string* error = nullptr);

}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_OCTOMAP_CONVERSIONS_H
