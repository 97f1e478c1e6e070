#include "scd_core/builder/searchable_space.h"

#include <stdexcept>

namespace spatial_change_detection
{
namespace builder
{
AxisBox toAxisBox(const SearchableBox& searchable)
{
  const Vec3 lo = searchable.box.min(), hi = searchable.box.max();
  AxisBox box;
  box.min = octomap::point3d(float(lo[0]), float(lo[1]), float(lo[2]));
  box.max = octomap::point3d(float(hi[0]), float(hi[1]), float(hi[2]));
  return box;
}

AxisBox loadSearchableCropBox(const std::string& path, const std::string& map_frame)
{
  SearchableBox searchable;
  std::string error;
  if (!loadSearchableFile(path, &searchable, &error))
    throw std::invalid_argument("searchable space file '" + path + "': " + error);
  if (!searchable.frame_id.empty() && searchable.frame_id != map_frame)
    throw std::invalid_argument("searchable space file '" + path + "' is in frame '" + searchable.frame_id +
                                "', the map in '" + map_frame + "' (boxes are not transformed)");
  AxisBox box = toAxisBox(searchable);
  box.validate();
  return box;
}

}  // namespace builder
}  // namespace spatial_change_detection
