#include "scd_core/detection_config.h"

#include <cmath>
#include <sstream>

namespace spatial_change_detection
{
namespace
{
bool isRatio(double value)
{
  return std::isfinite(value) && value >= 0.0 && value <= 1.0;
}

std::string validateBox(const BoundingBox& box)
{
  const Vec3 lo = box.min(), hi = box.max();
  for (int i = 0; i < 3; ++i)
  {
    if (!std::isfinite(lo[i]) || !std::isfinite(hi[i]) || !(lo[i] < hi[i]))
    {
      std::ostringstream text;
      text << "searchable box needs finite min < max on every axis; axis " << "xyz"[i] << " has [" << lo[i]
           << ", " << hi[i] << "]";
      return text.str();
    }
  }
  return "";
}
}  // namespace

std::string toString(Algorithm algorithm)
{
  return algorithm == Algorithm::Thesis ? "thesis" : "fast";
}

bool parseAlgorithm(const std::string& text, Algorithm* algorithm)
{
  if (text == "fast")
    *algorithm = Algorithm::Fast;
  else if (text == "thesis")
    *algorithm = Algorithm::Thesis;
  else
    return false;
  return true;
}

std::string DetectionConfig::validate() const
{
  if (!isRatio(exceeding_ratio))
    return "exceeding_ratio must be in [0, 1], got " + std::to_string(exceeding_ratio);
  if (!isRatio(missing_ratio))
    return "missing_ratio must be in [0, 1], got " + std::to_string(missing_ratio);
  if (!std::isfinite(volume_threshold_m3) || volume_threshold_m3 < 0.0)
    return "volume_threshold_m3 must be finite and >= 0, got " + std::to_string(volume_threshold_m3);
  if (!std::isfinite(min_extent_m) || min_extent_m < 0.0)
    return "min_extent_m must be finite and >= 0, got " + std::to_string(min_extent_m);
  if (!std::isfinite(min_width_m) || min_width_m < 0.0)
    return "min_width_m must be finite and >= 0, got " + std::to_string(min_width_m);
  if (num_threads < 1)
    return "num_threads must be >= 1, got " + std::to_string(num_threads);
  if (min_cells < 0)
    return "min_cells must be >= 0, got " + std::to_string(min_cells);
  if (!std::isfinite(tolerance_m) || tolerance_m < 0.0)
    return "tolerance_m must be finite and >= 0, got " + std::to_string(tolerance_m);
  if (!isRatio(free_max_probability))
    return "free_max_probability must be in [0, 1], got " + std::to_string(free_max_probability);
  if (!isRatio(occupied_min_probability))
    return "occupied_min_probability must be in [0, 1], got " + std::to_string(occupied_min_probability);
  if (!isRatio(exceeding_firm_free_min_fraction))
    return "exceeding_firm_free_min_fraction must be in [0, 1], got " + std::to_string(exceeding_firm_free_min_fraction);
  if (!(model_firm_free_max_probability > 0.0 && model_firm_free_max_probability < 0.5))
    return "model_firm_free_max_probability must be in (0, 0.5), got " + std::to_string(model_firm_free_max_probability);
  if (!std::isfinite(extent_growth_max_m) || extent_growth_max_m < 0.0)
    return "extent_growth_max_m must be finite and >= 0, got " + std::to_string(extent_growth_max_m);
  if (!std::isfinite(unseen_growth_m) || unseen_growth_m < 0.0)
    return "unseen_growth_m must be finite and >= 0, got " + std::to_string(unseen_growth_m);
  if (!std::isfinite(registration_max_shift_m) || registration_max_shift_m < 0.0)
    return "registration_max_shift_m must be finite and >= 0, got " + std::to_string(registration_max_shift_m);
  for (const Vec3& v : viewpoints_m)
    if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
      return "viewpoints_m must be finite points [m]";
  if (searchable)
    return validateBox(searchable->box);
  return "";
}

bool DetectionConfig::profile(const std::string& name, DetectionConfig* config)
{
  if (name != "robot" && name != "fixed-camera")
    return false;
  const Algorithm algorithm = config->algorithm;
  const int num_threads = config->num_threads;
  *config = DetectionConfig();
  config->algorithm = algorithm;  // how to compute, not what: kept
  config->num_threads = num_threads;
  if (name == "fixed-camera")
  {
    config->tolerance_m = 0.0;  // nothing moved but the objects: every shifted surface is real
    // A fixed camera's model may be one view (no firm free space); grazed space is what the
    // line-of-sight test (viewpoints_m) handles there.
    config->exceeding_firm_free_min_fraction = 0.0;
    // New objects cast shadows on a one-view model's surfaces (the table behind them): a
    // removed object's extent would grow over that hidden table.
    config->extent_growth_max_m = 0.0;
    // The cells themselves continue a short way instead: over the band the builder leaves
    // unknown in front of a surface (carve stop 0.04 m + half a voxel), not over a shadow.
    config->unseen_growth_m = 0.05;
  }
  return true;
}

DetectionConfig DetectionConfig::spec()
{
  DetectionConfig config;
  config.exceeding_ratio = 0.0;
  config.missing_ratio = 0.0;
  config.volume_threshold_m3 = 0.001;
  config.min_extent_m = 0.0;
  config.min_width_m = 0.0;
  config.min_cells = 0;
  config.tolerance_m = 0.0;
  config.free_max_probability = 1.0;
  config.occupied_min_probability = 0.0;
  config.registration_max_shift_m = 0.0;
  config.exceeding_firm_free_min_fraction = 0.0;
  config.unseen_growth_m = 0.0;
  config.extent_center = false;
  config.extent_growth_max_m = 0.0;
  return config;
}

}  // namespace spatial_change_detection
