#include "spatial_change_detection/builder/searchable_space.h"

#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace spatial_change_detection
{
namespace builder
{
namespace
{
octomap::point3d readCorner(const YAML::Node& root, const char* key)
{
  const YAML::Node n = root[key];
  if (!n || !n.IsSequence() || n.size() != 3)
    throw std::runtime_error(std::string("'") + key + "' must be a list of 3 numbers [m]");
  return octomap::point3d(n[0].as<float>(), n[1].as<float>(), n[2].as<float>());
}
}  // namespace

SearchableSpace loadSearchableSpace(const std::string& path)
{
  try
  {
    const YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap())
      throw std::runtime_error("not a YAML mapping");
    SearchableSpace s;
    if (root["frame_id"])
      s.frame_id = root["frame_id"].as<std::string>();
    s.box.min = readCorner(root, "min");
    s.box.max = readCorner(root, "max");
    s.box.validate();
    return s;
  }
  catch (const std::exception& e)  // YAML::Exception, std::invalid_argument, ours
  {
    throw std::runtime_error("searchable space file '" + path + "': " + e.what());
  }
}

}  // namespace builder
}  // namespace spatial_change_detection
