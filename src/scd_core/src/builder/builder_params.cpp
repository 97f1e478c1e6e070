#include "scd_core/builder/builder_params.h"

#include <optional>
#include <sstream>
#include <stdexcept>

#include "scd_core/builder/searchable_space.h"

namespace spatial_change_detection
{
namespace builder
{
namespace
{
std::optional<AxisBox> readCropParams(ParamSource& src)
{
  const std::vector<double> lo = src.getDoubleList("searchable_space/min", {});
  const std::vector<double> hi = src.getDoubleList("searchable_space/max", {});
  if (lo.empty() && hi.empty())
    return std::nullopt;
  if (lo.size() != 3 || hi.size() != 3)
    throw std::invalid_argument("searchable_space/min and searchable_space/max must both be [x, y, z] [m] or both []");
  AxisBox box;
  box.min = octomap::point3d(lo[0], lo[1], lo[2]);
  box.max = octomap::point3d(hi[0], hi[1], hi[2]);
  return box;
}

void readSensorModel(ParamSource& src, SensorModelConfig* s)
{
  s->prob_hit = src.getDouble("sensor_model/hit", s->prob_hit);
  s->prob_miss = src.getDouble("sensor_model/miss", s->prob_miss);
  s->clamp_min = src.getDouble("sensor_model/min", s->clamp_min);
  s->clamp_max = src.getDouble("sensor_model/max", s->clamp_max);
  s->max_range_m = src.getDouble("sensor_model/max_range", s->max_range_m);
}

IntegrationScheme readScheme(ParamSource& src)
{
  const std::string name = src.getString("integration_scheme", "ray_cast");
  if (name == "ray_cast")
    return IntegrationScheme::kRayCast;
  if (name == "projective")
    return IntegrationScheme::kProjective;
  throw std::invalid_argument("integration_scheme must be ray_cast or projective, not '" + name + "'");
}
}  // namespace

void BuilderNodeConfig::validate() const
{
  if (frame_id.empty())
    throw std::invalid_argument("frame_id must not be empty");
  integrator.validate();
  if (save_path.empty())
    throw std::invalid_argument("save_path must not be empty");
  if (tf_queue_size < 1)
    throw std::invalid_argument("tf_queue_size must be >= 1");
  if (!(crop_margin_m >= 0.0))
    throw std::invalid_argument("crop_margin_m must be >= 0 [m]");
  if (!(max_pose_jump_m >= 0.0))
    throw std::invalid_argument("max_pose_jump_m must be >= 0 [m] (0 = no check)");
}

std::string BuilderNodeConfig::toString() const
{
  std::ostringstream out;
  out << "frame_id " << frame_id << "; " << integrator.toString() << "; searchable_space_file '"
      << searchable_space_file << "'; crop_margin_m " << crop_margin_m << "; publish_rate_hz " << publish_rate_hz << "; save_path '" << save_path
      << "'; save_dir '" << save_dir
      << "'; save_on_shutdown " << (save_on_shutdown ? "true" : "false") << "; tf_queue_size " << tf_queue_size
      << "; max_pose_jump_m " << max_pose_jump_m;
  return out.str();
}

BuilderNodeConfig readBuilderNodeConfig(ParamSource& src)
{
  BuilderNodeConfig c;
  c.frame_id = src.getString("frame_id", c.frame_id);
  c.integrator.resolution_m = src.getDouble("resolution", c.integrator.resolution_m);
  readSensorModel(src, &c.integrator.sensor_model);
  c.integrator.num_threads = src.getInt("num_threads", c.integrator.num_threads);
  c.integrator.scheme = readScheme(src);
  c.integrator.carve_stop_before_endpoint_m =
      src.getDouble("carve_stop_before_endpoint_m", c.integrator.carve_stop_before_endpoint_m);
  c.searchable_space_file = src.getString("searchable_space_file", c.searchable_space_file);
  c.crop_margin_m = src.getDouble("crop_margin_m", c.crop_margin_m);
  c.integrator.crop = readCropParams(src);
  c.publish_rate_hz = src.getDouble("publish_rate_hz", c.publish_rate_hz);
  c.save_path = src.getString("save_path", c.save_path);
  c.save_dir = src.getString("save_dir", c.save_dir);
  c.save_on_shutdown = src.getBool("save_on_shutdown", c.save_on_shutdown);
  c.tf_queue_size = src.getInt("tf_queue_size", c.tf_queue_size);
  c.max_pose_jump_m = src.getDouble("max_pose_jump_m", c.max_pose_jump_m);
  if (!c.searchable_space_file.empty())
  {
    // The file wins over the params: it is what the searchable-space tool writes.
    c.integrator.crop = loadSearchableCropBox(c.searchable_space_file, c.frame_id);
  }
  c.validate();
  if (c.integrator.crop)
    c.integrator.crop = c.integrator.crop->grown(c.crop_margin_m);
  return c;
}

}  // namespace builder
}  // namespace spatial_change_detection
