// FastIntegrator::integrate(DepthFrame): depth frames, ray cast or projective (IntegrationScheme).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "morton_update.h"
#include "parallel_update.h"
#include "point_key.h"
#include "projective_pass.h"
#include "ray_caster.h"
#include "stage_clock.h"
#include "scd_core/builder/fast_integrator.h"

namespace spatial_change_detection
{
namespace builder
{
namespace
{
/** Calls visit(world point) for each pixel with a return, with depthMToPoints' arithmetic. */
template <class Visit>
void forEachPoint(const DepthFrame& f, Visit visit)
{
  const PinholeIntrinsics& k = f.intrinsics;
  std::vector<float> slope_x(std::size_t(k.width));
  for (int u = 0; u < k.width; ++u)
    slope_x[std::size_t(u)] = float((u - k.cx) / k.fx);
  const double(&r)[3][3] = f.rotation;
  const auto* bytes = reinterpret_cast<const unsigned char*>(f.depth_m);
  for (int v = 0; v < k.height; ++v)
  {
    const float* row = reinterpret_cast<const float*>(bytes + std::size_t(v) * f.step_bytes);
    const float slope_y = float((v - k.cy) / k.fy);
    for (int u = 0; u < k.width; ++u)
    {
      const float z = row[u];
      if (!(std::isfinite(z) && z > 0.f))
        continue;
      const double x = slope_x[std::size_t(u)] * z, y = slope_y * z;
      visit(octomap::point3d(float(r[0][0] * x + r[0][1] * y + r[0][2] * z + f.origin.x()),
                             float(r[1][0] * x + r[1][1] * y + r[1][2] * z + f.origin.y()),
                             float(r[2][0] * x + r[2][1] * y + r[2][2] * z + f.origin.z())));
    }
  }
}

/** The frame's pixels with a return, in the tree's frame. */
void framePoints(const DepthFrame& f, octomap::Pointcloud* out)
{
  out->clear();
  out->reserve(std::size_t(f.intrinsics.width) * std::size_t(f.intrinsics.height));
  forEachPoint(f, [out](const octomap::point3d& p) { out->push_back(p); });
}

/**
 * Merges ascending free and occupied codes into *out: ascending, one code per key, occupied over
 * free (as ray casting never marks an endpoint voxel free).
 */
void mergeCodes(const std::vector<std::uint64_t>& free, const std::vector<std::uint64_t>& occupied,
                std::vector<std::uint64_t>* out)
{
  out->resize(free.size() + occupied.size());
  std::merge(free.begin(), free.end(), occupied.begin(), occupied.end(), out->begin());
  std::size_t n = 0;
  for (std::size_t i = 0; i < out->size(); ++i)
  {
    const std::uint64_t c = (*out)[i];
    if (n > 0 && ((*out)[n - 1] >> 1) == (c >> 1))
      (*out)[n - 1] |= c;  // the same key twice: the occupied one (bit 0 set) wins
    else
      (*out)[n++] = c;
  }
  out->resize(n);
}
}  // namespace

void DepthFrame::validate() const
{
  intrinsics.validate();
  if (depth_m == nullptr)
    throw std::invalid_argument("depth frame: no image data");
  if (step_bytes < std::size_t(intrinsics.width) * sizeof(float))
    throw std::invalid_argument("depth frame: row step is smaller than width * 4 bytes");
  bool finite = std::isfinite(origin.x()) && std::isfinite(origin.y()) && std::isfinite(origin.z());
  for (const auto& row : rotation)
    for (double v : row)
      finite = finite && std::isfinite(v);
  if (!finite)
    throw std::invalid_argument("depth frame: the sensor pose is not finite");
}

IntegrationStats FastIntegrator::integrate(const DepthFrame& frame, octomap::OcTree& tree,
                                           std::vector<CellChange>* changes)
{
  frame.validate();
  StageClock t;
  if (config_.scheme == IntegrationScheme::kRayCast)
  {
    framePoints(frame, &frame_points_);
    double convert_ms, convert_cpu_ms;
    t.lap(&convert_ms, &convert_cpu_ms);
    IntegrationStats s = integrate(frame_points_, frame.origin, tree, changes);
    s.prepare_ms += convert_ms;
    s.prepare_cpu_ms += convert_cpu_ms;
    return s;
  }
  if (changes)
    changes->clear();
  if (std::fabs(tree.getResolution() - config_.resolution_m) > 1e-9)
    throw std::invalid_argument("FastIntegrator: tree resolution " + std::to_string(tree.getResolution()) +
                                " m differs from the configured " + std::to_string(config_.resolution_m) + " m");
  octomap::OcTreeKey key_origin;
  if (!tree.coordToKeyChecked(frame.origin, key_origin))
    throw std::invalid_argument("FastIntegrator: sensor origin is outside the tree's range");
  octomap::OcTreeKey crop_lo(0, 0, 0), crop_hi(0xffff, 0xffff, 0xffff);
  if (config_.crop && !(tree.coordToKeyChecked(config_.crop->min, crop_lo) &&
                        tree.coordToKeyChecked(config_.crop->max, crop_hi)))
    throw std::invalid_argument("FastIntegrator: crop box is outside the tree's coordinate range");
  const KeyBox crop = KeyBox::fromKeys(tree, crop_lo, crop_hi);

  IntegrationStats stats;
  // Occupied: the endpoint voxels in range and in the crop box, as the ray-cast scheme takes them.
  const double factor = 1. / tree.getResolution(), max_range = config_.sensor_model.max_range_m;
  octomap::OcTreeKey lo = key_origin, hi = key_origin, previous(0, 0, 0);
  bool has_previous = false;
  occupied_codes_.clear();
  forEachPoint(frame, [&](const octomap::point3d& p) {
    ++stats.input_points;
    octomap::OcTreeKey k;
    if (!pointKey(factor, p, &k))
    {
      ++stats.skipped_points;
      return;
    }
    // Neighbouring pixels mostly share a voxel: the sort below then gets a fraction of the points.
    if (has_previous && k == previous)
      return;
    has_previous = true;
    previous = k;
    for (unsigned i = 0; i < 3; ++i)
    {
      lo[i] = std::min(lo[i], k[i]);
      hi[i] = std::max(hi[i], k[i]);
    }
    if ((max_range < 0. || (tree.keyToCoord(k) - frame.origin).norm() <= max_range) && crop.contains(k))
      occupied_codes_.push_back(updateCode(k, true));
  });
  sortCodes(&occupied_codes_, &frame_codes_);
  occupied_codes_.erase(std::unique(occupied_codes_.begin(), occupied_codes_.end()), occupied_codes_.end());
  stats.unique_endpoints = occupied_codes_.size();
  t.lap(&stats.prepare_ms, &stats.prepare_cpu_ms);

  free_codes_.clear();
  const ProjectiveLimits limits{ lo, hi, config_.crop ? &crop : nullptr, max_range,
                                 0.5 * tree.getResolution() + config_.carve_stop_before_endpoint_m };
  projective_->freeCodes(frame, tree, limits, config_.num_threads, &free_codes_);
  // Every ray starts in the sensor's voxel, whose centre may lie behind the image plane.
  if (stats.input_points > stats.skipped_points && crop.contains(key_origin))
  {
    const std::uint64_t c = updateCode(key_origin, false);
    const auto at = std::lower_bound(free_codes_.begin(), free_codes_.end(), c);
    if (at == free_codes_.end() || *at != c)
      free_codes_.insert(at, c);
  }
  t.lap(&stats.cast_ms, &stats.cast_cpu_ms);
  mergeCodes(free_codes_, occupied_codes_, &frame_codes_);
  stats.occupied_updates = occupied_codes_.size();
  stats.free_updates = frame_codes_.size() - occupied_codes_.size();
  t.lap(&stats.sort_ms, &stats.sort_cpu_ms);
  update_->apply(tree, frame_codes_, config_.num_threads, changes);
  t.lap(&stats.update_ms, &stats.update_cpu_ms);
  return stats;
}

}  // namespace builder
}  // namespace spatial_change_detection
