/**
 * @file searchable_space.h
 * @brief Reads the shared searchable-space YAML (frame_id, min: [x, y, z], max: [x, y, z] [m]). ROS-free.
 */
#ifndef SPATIAL_CHANGE_DETECTION_BUILDER_SEARCHABLE_SPACE_H
#define SPATIAL_CHANGE_DETECTION_BUILDER_SEARCHABLE_SPACE_H

#include <string>

#include "spatial_change_detection/builder/integrator_config.h"

namespace spatial_change_detection
{
namespace builder
{
/** A searchable space box and the frame its corners are in. */
struct SearchableSpace
{
  std::string frame_id = "world";
  AxisBox box;
};

/**
 * Loads a searchable-space file.
 * @throws std::runtime_error (with the path) if the file cannot be read, a key is missing or not
 *         3 numbers, or the box is invalid (max <= min on some axis).
 */
SearchableSpace loadSearchableSpace(const std::string& path);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SPATIAL_CHANGE_DETECTION_BUILDER_SEARCHABLE_SPACE_H
