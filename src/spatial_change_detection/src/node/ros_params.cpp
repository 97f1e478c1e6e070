#include "ros_params.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace spatial_change_detection
{
namespace
{
bool toDouble(XmlRpc::XmlRpcValue& value, double* out)
{
  if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    *out = static_cast<double>(value);
  else if (value.getType() == XmlRpc::XmlRpcValue::TypeInt)
    *out = static_cast<int>(value);
  else
    return false;
  return true;
}

bool toVector(XmlRpc::XmlRpcValue& value, std::vector<double>* out)
{
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray)
    return false;
  out->assign(value.size(), 0.0);
  for (int i = 0; i < value.size(); ++i)
    if (!toDouble(value[i], &(*out)[i]))
      return false;
  return true;
}

std::string stringMember(XmlRpc::XmlRpcValue& value, const std::string& key, const std::string& fallback)
{
  if (!value.hasMember(key) || value[key].getType() != XmlRpc::XmlRpcValue::TypeString)
    return fallback;
  return static_cast<std::string>(value[key]);
}

bool regionFromParams(const std::string& id, XmlRpc::XmlRpcValue& value, Region* region, std::string* error)
{
  std::vector<double> center, size;
  if (value.getType() != XmlRpc::XmlRpcValue::TypeStruct || !value.hasMember("center") || !value.hasMember("size") ||
      !toVector(value["center"], &center) || !toVector(value["size"], &size))
  {
    *error = "region '" + id + "': needs center and size as lists of 3 numbers [m]";
    return false;
  }
  return makeRegion(id, stringMember(value, "name", id), center, size, stringMember(value, "state", ""), region, error);
}

bool toPoints(XmlRpc::XmlRpcValue& value, std::vector<Vec3>* out)
{
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray)
    return false;
  out->clear();
  for (int i = 0; i < value.size(); ++i)
  {
    std::vector<double> p;
    if (!toVector(value[i], &p) || p.size() != 3)
      return false;
    out->push_back({ p[0], p[1], p[2] });
  }
  return true;
}
}  // namespace

std::string NodeConfig::validate() const
{
  if (!param_error.empty())
    return param_error;
  if (mode != "octree" && mode != "regions")
    return "~mode must be 'octree' or 'regions', got '" + mode + "'";
  if (!(std::isfinite(max_rate_hz) && max_rate_hz > 0.0))
    return "~max_rate_hz must be > 0";
  if (!(std::isfinite(regions_check_period_s) && regions_check_period_s > 0.0))
    return "~regions_check_period_s must be > 0";
  if (!(std::isfinite(input_timeout_s) && input_timeout_s > 0.0))
    return "~input_timeout_s must be > 0";
  if (!camera_frame.empty() && fixed_frame.empty())
    return "~camera_frame needs a ~fixed_frame to look the camera up in";
  if (!(exceeding_firm_free_min_fraction >= 0.0 && exceeding_firm_free_min_fraction <= 1.0))
    return "~exceeding_firm_free_min_fraction must be in [0, 1]";
  if (!(model_firm_free_max_probability > 0.0 && model_firm_free_max_probability < 0.5))
    return "~model_firm_free_max_probability must be in (0, 0.5)";
  if (!(std::isfinite(unseen_growth_m) && unseen_growth_m >= 0.0))
    return "~unseen_growth_m must be finite and >= 0 [m]";
  const std::string head_on_error = head_on.validate();
  if (!head_on_error.empty())
    return "~camera_*/~head_on_*: " + head_on_error;
  return "";
}

NodeConfig readNodeConfig(const ros::NodeHandle& pnh)
{
  NodeConfig config;
  pnh.param("mode", config.mode, config.mode);
  pnh.param("max_rate_hz", config.max_rate_hz, config.max_rate_hz);
  pnh.param("regions_namespace", config.regions_namespace, config.regions_namespace);
  pnh.param("regions_check_period_s", config.regions_check_period_s, config.regions_check_period_s);
  pnh.param("input_timeout_s", config.input_timeout_s, config.input_timeout_s);
  pnh.param("searchable_file", config.searchable_file, config.searchable_file);
  pnh.param("fixed_frame", config.fixed_frame, config.fixed_frame);
  pnh.param("incremental", config.incremental, config.incremental);
  pnh.param("changes_topic", config.changes_topic, config.changes_topic);
  pnh.param("target_deltas", config.target_deltas, config.target_deltas);
  pnh.param("delta_topic", config.delta_topic, config.delta_topic);
  pnh.param("camera_frame", config.camera_frame, config.camera_frame);
  pnh.param("camera_hfov_deg", config.head_on.hfov_deg, config.head_on.hfov_deg);
  pnh.param("camera_vfov_deg", config.head_on.vfov_deg, config.head_on.vfov_deg);
  pnh.param("camera_max_range_m", config.head_on.max_range_m, config.head_on.max_range_m);
  pnh.param("head_on_max_incidence_deg", config.head_on.max_incidence_deg, config.head_on.max_incidence_deg);
  pnh.param("exceeding_firm_free_min_fraction", config.exceeding_firm_free_min_fraction,
            config.exceeding_firm_free_min_fraction);
  pnh.param("model_firm_free_max_probability", config.model_firm_free_max_probability,
            config.model_firm_free_max_probability);
  pnh.param("unseen_growth_m", config.unseen_growth_m, config.unseen_growth_m);
  XmlRpc::XmlRpcValue points;
  if (pnh.getParam("viewpoints_m", points) && !toPoints(points, &config.viewpoints_m))
    config.param_error = "~viewpoints_m must be a list of [x, y, z] points [m]";
  return config;
}

DetectionConfig toDetectionConfig(const DetectorConfig& dynamic)
{
  DetectionConfig config;
  config.exceeding_ratio = dynamic.exceeding_ratio;
  config.missing_ratio = dynamic.missing_ratio;
  config.volume_threshold_m3 = dynamic.volume_threshold_m3;
  config.min_extent_m = dynamic.min_extent_m;
  config.min_width_m = dynamic.min_width_m;
  config.min_cells = dynamic.min_cells;
  config.tolerance_m = dynamic.tolerance_m;
  config.free_max_probability = dynamic.free_max_probability;
  config.occupied_min_probability = dynamic.occupied_min_probability;
  config.registration_max_shift_m = dynamic.registration_max_shift_m;
  config.extent_center = dynamic.extent_center;
  config.extent_growth_max_m = dynamic.extent_growth_max_m;
  config.num_threads = dynamic.num_threads;
  if (!parseAlgorithm(dynamic.algorithm, &config.algorithm))
    config.algorithm = Algorithm::Fast;  // the cfg enum only offers valid names
  if (dynamic.use_searchable_box)
  {
    config.searchable = SearchableBox{ "", BoundingBox::fromMinMax(
                                               { dynamic.searchable_min_x_m, dynamic.searchable_min_y_m,
                                                 dynamic.searchable_min_z_m },
                                               { dynamic.searchable_max_x_m, dynamic.searchable_max_y_m,
                                                 dynamic.searchable_max_z_m }) };
  }
  return config;
}

void setSearchable(const SearchableBox& box, DetectorConfig* dynamic)
{
  const Vec3 lo = box.box.min(), hi = box.box.max();
  dynamic->use_searchable_box = true;
  dynamic->searchable_min_x_m = lo[0];
  dynamic->searchable_min_y_m = lo[1];
  dynamic->searchable_min_z_m = lo[2];
  dynamic->searchable_max_x_m = hi[0];
  dynamic->searchable_max_y_m = hi[1];
  dynamic->searchable_max_z_m = hi[2];
}

bool regionsFromParams(XmlRpc::XmlRpcValue& value, RegionSet* out, std::vector<std::string>* errors)
{
  out->regions.clear();
  if (value.getType() != XmlRpc::XmlRpcValue::TypeStruct || !value.hasMember("regions") ||
      value["regions"].getType() != XmlRpc::XmlRpcValue::TypeStruct)
  {
    errors->push_back("needs a 'regions' map of {id: {name, center, size, state}}");
    return false;
  }
  out->frame_id = stringMember(value, "frame_id", "");
  for (auto& entry : value["regions"])
  {
    Region region;
    std::string error;
    if (regionFromParams(entry.first, entry.second, &region, &error))
      out->regions.push_back(region);
    else
      errors->push_back(error);
  }
  std::sort(out->regions.begin(), out->regions.end(), [](const Region& a, const Region& b) { return a.id < b.id; });
  return true;
}

}  // namespace spatial_change_detection
