#include "scd_core/regions_io.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace spatial_change_detection
{
namespace
{
bool readFile(const std::string& path, std::string* text)
{
  std::ifstream in(path);
  if (!in)
    return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  *text = buffer.str();
  return true;
}

/// A YAML sequence of exactly 3 numbers; throws YAML::Exception on non-numbers.
bool readVec3(const YAML::Node& node, std::vector<double>* out)
{
  if (!node || !node.IsSequence() || node.size() != 3)
    return false;
  out->clear();
  for (const YAML::Node& value : node)
    out->push_back(value.as<double>());
  return true;
}

bool parseRegion(const std::string& id, const YAML::Node& node, Region* region, std::string* error)
{
  if (!node.IsMap())
  {
    *error = "region '" + id + "' must be a map {name, center, size, state}";
    return false;
  }
  std::vector<double> center, size;
  if (!readVec3(node["center"], &center) || !readVec3(node["size"], &size))
  {
    *error = "region '" + id + "': center and size must be lists of 3 numbers [m]";
    return false;
  }
  const std::string name = node["name"] ? node["name"].as<std::string>() : id;
  const std::string state = node["state"] ? node["state"].as<std::string>() : "";
  return makeRegion(id, name, center, size, state, region, error);
}
}  // namespace

bool makeRegion(const std::string& id, const std::string& name, const std::vector<double>& center,
                const std::vector<double>& size, const std::string& state, Region* region, std::string* error)
{
  BoxState box_state;
  if (!parseBoxState(state, &box_state))
  {
    *error = "region '" + id + "': state must be 'free' or 'occupied', got '" + state + "'";
    return false;
  }
  if (center.size() != 3 || size.size() != 3)
  {
    *error = "region '" + id + "': center and size need 3 values each";
    return false;
  }
  region->id = id;
  region->name = name;
  region->box = BoundingBox({ center[0], center[1], center[2] }, { size[0], size[1], size[2] }, box_state);
  *error = validateRegion(*region);
  return error->empty();
}

bool parseRegionsYaml(const std::string& text, RegionSet* out, std::vector<std::string>* errors)
{
  try
  {
    const YAML::Node root = YAML::Load(text);
    if (!root.IsMap() || !root["regions"] || !(root["regions"].IsMap() || root["regions"].IsNull()))
    {
      errors->push_back("regions YAML needs a 'regions' map of {id: {name, center, size, state}}");
      return false;
    }
    out->frame_id = root["frame_id"] ? root["frame_id"].as<std::string>() : "";
    out->regions.clear();
    for (const auto& entry : root["regions"])
    {
      const std::string id = entry.first.as<std::string>();
      Region region;
      std::string error;
      try
      {
        if (parseRegion(id, entry.second, &region, &error))
          out->regions.push_back(region);
        else
          errors->push_back(error);
      }
      catch (const YAML::Exception& e)
      {
        errors->push_back("region '" + id + "': " + e.what());
      }
    }
  }
  catch (const YAML::Exception& e)
  {
    errors->push_back(std::string("regions YAML: ") + e.what());
    return false;
  }
  std::sort(out->regions.begin(), out->regions.end(), [](const Region& a, const Region& b) { return a.id < b.id; });
  return true;
}

bool loadRegionsFile(const std::string& path, RegionSet* out, std::vector<std::string>* errors)
{
  std::string text;
  if (!readFile(path, &text))
  {
    errors->push_back("cannot read regions file '" + path + "'");
    return false;
  }
  return parseRegionsYaml(text, out, errors);
}

bool parseSearchableYaml(const std::string& text, SearchableBox* out, std::string* error)
{
  try
  {
    const YAML::Node root = YAML::Load(text);
    std::vector<double> lo, hi;
    if (!root.IsMap() || !readVec3(root["min"], &lo) || !readVec3(root["max"], &hi))
    {
      *error = "searchable YAML needs min: [x, y, z] and max: [x, y, z] [m]";
      return false;
    }
    out->frame_id = root["frame_id"] ? root["frame_id"].as<std::string>() : "";
    out->box = BoundingBox::fromMinMax({ lo[0], lo[1], lo[2] }, { hi[0], hi[1], hi[2] });
    DetectionConfig check;
    check.searchable = *out;
    *error = check.validate();
    return error->empty();
  }
  catch (const YAML::Exception& e)
  {
    *error = std::string("searchable YAML: ") + e.what();
    return false;
  }
}

bool loadSearchableFile(const std::string& path, SearchableBox* out, std::string* error)
{
  std::string text;
  if (!readFile(path, &text))
  {
    *error = "cannot read searchable file '" + path + "'";
    return false;
  }
  return parseSearchableYaml(text, out, error);
}

}  // namespace spatial_change_detection
