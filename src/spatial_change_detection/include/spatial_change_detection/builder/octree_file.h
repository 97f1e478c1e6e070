/**
 * @file octree_file.h
 * @brief Saving a built tree to OctoMap's own file formats. ROS-free.
 */
#ifndef SPATIAL_CHANGE_DETECTION_BUILDER_OCTREE_FILE_H
#define SPATIAL_CHANGE_DETECTION_BUILDER_OCTREE_FILE_H

#include <string>

#include <octomap/OcTree.h>

namespace spatial_change_detection
{
namespace builder
{
/**
 * Writes the tree: ".bt" -> binary (free/occupied only, octomap's writeBinary), ".ot" -> full
 * (log-odds kept, octomap's write). Both load with liboctomap / octovis.
 * @return false and *error (if given) on another extension or a write failure.
 */
bool saveOctree(const octomap::OcTree& tree, const std::string& path, std::string* error = nullptr);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_BUILDER_OCTREE_FILE_H
