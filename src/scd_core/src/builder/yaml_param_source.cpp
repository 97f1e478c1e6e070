#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "scd_core/builder/builder_params.h"

namespace spatial_change_detection
{
namespace builder
{
struct YamlParamSource::Values
{
  std::map<std::string, YAML::Node> by_name;

  void flatten(const YAML::Node& node, const std::string& prefix)
  {
    for (const auto& kv : node)
    {
      const std::string name = prefix + kv.first.as<std::string>();
      if (kv.second.IsMap())
        flatten(kv.second, name + "/");
      else
        by_name[name] = kv.second;
    }
  }
};

namespace
{
template <class T>
T lookup(const std::map<std::string, YAML::Node>& values, const std::string& path, const std::string& name,
         const T& fallback)
{
  const auto it = values.find(name);
  if (it == values.end() || it->second.IsNull())
    return fallback;
  try
  {
    return it->second.as<T>();
  }
  catch (const YAML::Exception& e)
  {
    throw std::invalid_argument("parameter '" + name + "' in " + path + " has the wrong type: " + e.what());
  }
}
}  // namespace

YamlParamSource::YamlParamSource(const std::string& path) : values_(new Values), path_(path)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e)
  {
    throw std::runtime_error("cannot read parameter file '" + path + "': " + e.what());
  }
  if (!root.IsMap())
    throw std::runtime_error("parameter file '" + path + "' is not a YAML mapping");
  values_->flatten(root, "");
}

YamlParamSource::~YamlParamSource() = default;

double YamlParamSource::getDouble(const std::string& n, double f)
{
  asked_.insert(n);
  return lookup(values_->by_name, path_, n, f);
}
int YamlParamSource::getInt(const std::string& n, int f)
{
  asked_.insert(n);
  return lookup(values_->by_name, path_, n, f);
}
bool YamlParamSource::getBool(const std::string& n, bool f)
{
  asked_.insert(n);
  return lookup(values_->by_name, path_, n, f);
}
std::string YamlParamSource::getString(const std::string& n, const std::string& f)
{
  asked_.insert(n);
  return lookup(values_->by_name, path_, n, f);
}
std::vector<double> YamlParamSource::getDoubleList(const std::string& n, const std::vector<double>& f)
{
  asked_.insert(n);
  return lookup(values_->by_name, path_, n, f);
}

std::set<std::string> YamlParamSource::presentNames() const
{
  std::set<std::string> names;
  for (const auto& kv : values_->by_name)
    names.insert(kv.first);
  return names;
}

}  // namespace builder
}  // namespace spatial_change_detection
