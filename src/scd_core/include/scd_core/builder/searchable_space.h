/**
 * @file searchable_space.h
 * @brief The shared searchable-space file (regions_io.h's loader and SearchableBox) as the
 *        integrator's crop box. ROS-free.
 */
#ifndef SCD_CORE_BUILDER_SEARCHABLE_SPACE_H
#define SCD_CORE_BUILDER_SEARCHABLE_SPACE_H

#include <string>

#include "scd_core/builder/integrator_config.h"
#include "scd_core/regions_io.h"

namespace spatial_change_detection
{
namespace builder
{
/// The box of a SearchableBox as the integrator's crop box [m].
AxisBox toAxisBox(const SearchableBox& searchable);

/**
 * Loads a searchable-space file (loadSearchableFile) for a map in `map_frame`; a file without
 * frame_id is taken in it.
 * @throws std::invalid_argument (with the path) if the file cannot be read or parsed, the box is
 *         invalid (max <= min on some axis), or it is in another frame (boxes are not transformed).
 */
AxisBox loadSearchableCropBox(const std::string& path, const std::string& map_frame);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_SEARCHABLE_SPACE_H
