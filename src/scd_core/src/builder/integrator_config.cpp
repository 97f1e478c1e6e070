#include "scd_core/builder/integrator_config.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace spatial_change_detection
{
namespace builder
{
namespace
{
void require(bool ok, const std::string& what)
{
  if (!ok)
    throw std::invalid_argument(what);
}

bool isProbability(double p)
{
  return std::isfinite(p) && p > 0. && p < 1.;
}
}  // namespace

bool AxisBox::contains(const octomap::point3d& p) const
{
  for (unsigned i = 0; i < 3; ++i)
    if (p(i) < min(i) || p(i) > max(i))
      return false;
  return true;
}

void AxisBox::validate() const
{
  for (unsigned i = 0; i < 3; ++i)
  {
    require(std::isfinite(min(i)) && std::isfinite(max(i)), "box corners must be finite");
    require(max(i) > min(i), "box max must be > min on every axis (axis " + std::to_string(i) + ": min " +
                                 std::to_string(min(i)) + ", max " + std::to_string(max(i)) + ")");
  }
}

AxisBox AxisBox::grown(double margin_m) const
{
  const octomap::point3d margin(margin_m, margin_m, margin_m);
  return AxisBox{ min - margin, max + margin };
}

void IntegratorConfig::validate() const
{
  require(std::isfinite(resolution_m) && resolution_m > 0., "resolution must be finite and > 0 [m]");
  // 2^16 voxels per axis must still cover a warehouse; below 1 mm the key space is ~65 m wide.
  require(resolution_m >= 0.001, "resolution must be >= 0.001 m (OctoMap's key space would be too small)");
  const SensorModelConfig& s = sensor_model;
  require(isProbability(s.prob_hit) && s.prob_hit > 0.5, "sensor_model/hit must be in (0.5, 1)");
  require(isProbability(s.prob_miss) && s.prob_miss < 0.5, "sensor_model/miss must be in (0, 0.5)");
  require(isProbability(s.clamp_min) && isProbability(s.clamp_max) && s.clamp_min < s.clamp_max,
          "sensor_model/min and sensor_model/max must satisfy 0 < min < max < 1");
  require(std::isfinite(s.max_range_m) && s.max_range_m != 0.,
          "sensor_model/max_range must be finite and != 0 [m] (< 0 means unlimited)");
  require(num_threads >= 1 && num_threads <= 16, "num_threads must be in 1..16");
  require(std::isfinite(carve_stop_before_endpoint_m) && carve_stop_before_endpoint_m >= 0.,
          "carve_stop_before_endpoint_m must be finite and >= 0 [m]");
  if (crop)
    crop->validate();
}

std::string IntegratorConfig::toString() const
{
  std::ostringstream out;
  out << "resolution " << resolution_m << " m, hit " << sensor_model.prob_hit << ", miss " << sensor_model.prob_miss
      << ", clamp [" << sensor_model.clamp_min << ", " << sensor_model.clamp_max << "], max_range "
      << (sensor_model.max_range_m < 0 ? std::string("unlimited") : std::to_string(sensor_model.max_range_m) + " m")
      << ", threads " << num_threads << ", "
      << (scheme == IntegrationScheme::kProjective ? "projective" : "ray cast") << ", carve stop "
      << carve_stop_before_endpoint_m << " m, crop ";
  if (crop)
    out << "[" << crop->min.x() << ", " << crop->min.y() << ", " << crop->min.z() << "] .. [" << crop->max.x() << ", "
        << crop->max.y() << ", " << crop->max.z() << "] m";
  else
    out << "none";
  return out.str();
}

}  // namespace builder
}  // namespace spatial_change_detection
