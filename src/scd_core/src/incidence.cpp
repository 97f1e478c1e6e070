#include "scd_core/incidence.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "firm_free.h"
#include "scd_core/visibility.h"

namespace spatial_change_detection
{
namespace
{
constexpr double kDegToRad = M_PI / 180.0;
constexpr int kNormalRadiusCells = 2;
// A cell whose centre lies a hair outside the frustum is still partly imaged, and a sampled pose
// lags the camera by up to the view spacing: widen each half angle by this much.
constexpr double kFrustumMarginDeg = 3.0;

double dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec3 sub(const Vec3& a, const Vec3& b)
{
  return { { a[0] - b[0], a[1] - b[1], a[2] - b[2] } };
}

double norm(const Vec3& a)
{
  return std::sqrt(dot(a, a));
}

/// In the frustum and range of `view`; `to_cell` is cell - camera [m].
bool inFrustum(const CameraView& view, const Vec3& to_cell, const HeadOnConfig& config)
{
  const double z = dot(to_cell, view.forward);
  if (z <= 0.0 || norm(to_cell) > config.max_range_m)
    return false;
  return std::abs(dot(to_cell, view.right)) <= z * std::tan((0.5 * config.hfov_deg + kFrustumMarginDeg) * kDegToRad) &&
         std::abs(dot(to_cell, view.down)) <= z * std::tan((0.5 * config.vfov_deg + kFrustumMarginDeg) * kDegToRad);
}
}  // namespace

std::string HeadOnConfig::validate() const
{
  if (!(hfov_deg > 0.0 && hfov_deg < 180.0) || !(vfov_deg > 0.0 && vfov_deg < 180.0))
    return "head-on test: fields of view must be in (0, 180) deg";
  if (!(max_range_m > 0.0) || !std::isfinite(max_range_m))
    return "head-on test: max_range_m must be finite and > 0 [m]";
  if (!(max_incidence_deg > 0.0 && max_incidence_deg <= 90.0))
    return "head-on test: max_incidence_deg must be in (0, 90] deg";
  return "";
}

std::int64_t CameraViewSet::bucket(const Vec3& p) const
{
  // 21 bits per axis: +-1e6 spacings, far beyond any warehouse at centimetre spacing.
  std::int64_t key = 0;
  for (int i = 0; i < 3; ++i)
    key = (key << 21) | ((static_cast<std::int64_t>(std::floor(p[i] / spacing_m_)) + (1 << 20)) & ((1 << 21) - 1));
  return key;
}

bool CameraViewSet::add(const CameraView& view)
{
  const std::int64_t key = bucket(view.position_m);
  std::vector<std::size_t>& same = buckets_[key];
  const double min_cos = std::cos(angle_deg_ * kDegToRad);
  for (std::size_t i : same)
    if (norm(sub(views_[i].position_m, view.position_m)) < spacing_m_ && dot(views_[i].forward, view.forward) >= min_cos)
      return false;
  same.push_back(views_.size());
  views_.push_back(view);
  return true;
}

void CameraViewSet::clear()
{
  views_.clear();
  buckets_.clear();
}

bool surfaceNormal(const octomap::OcTree& tree, const Cell& cell, const EvidenceRule& rule, Vec3* normal)
{
  const double size = cell.size(tree.getResolution());
  const Vec3 c = cell.box(tree.getResolution()).center();
  Vec3 sum{ { 0, 0, 0 } };
  for (int dx = -kNormalRadiusCells; dx <= kNormalRadiusCells; ++dx)
    for (int dy = -kNormalRadiusCells; dy <= kNormalRadiusCells; ++dy)
      for (int dz = -kNormalRadiusCells; dz <= kNormalRadiusCells; ++dz)
      {
        if (dx == 0 && dy == 0 && dz == 0)
          continue;
        const octomap::OcTreeNode* node = tree.search(c[0] + dx * size, c[1] + dy * size, c[2] + dz * size);
        if (!node || rule.classify(tree.isNodeOccupied(node), node->getLogOdds()) != Evidence::Free)
          continue;
        const double len = std::sqrt(double(dx * dx + dy * dy + dz * dz));
        sum[0] += dx / len;
        sum[1] += dy / len;
        sum[2] += dz / len;
      }
  const double n = norm(sum);
  if (n < 1e-9)
    return false;
  *normal = { { sum[0] / n, sum[1] / n, sum[2] / n } };
  return true;
}

bool seenHeadOn(const Cell& cell, const octomap::OcTree& model, const octomap::OcTree& target,
                const std::vector<CameraView>& views, const HeadOnConfig& config, const EvidenceRule& rule)
{
  const Vec3 c = cell.box(model.getResolution()).center();
  Vec3 normal{ { 0, 0, 0 } };
  const bool has_normal = surfaceNormal(model, cell, rule, &normal);
  const double min_cos = std::cos(config.max_incidence_deg * kDegToRad);
  std::vector<Vec3> candidates;
  for (const CameraView& view : views)
  {
    const Vec3 to_cell = sub(c, view.position_m);
    if (!inFrustum(view, to_cell, config))
      continue;
    // The camera lies on the surface's free side within the cone around the normal.
    if (has_normal && -dot(to_cell, normal) < min_cos * norm(to_cell))
      continue;
    candidates.push_back(view.position_m);
  }
  if (candidates.empty())
    return false;
  return !visibleCells({ cell }, target, candidates, rule).empty();
}

std::size_t dropGrazedMissing(std::vector<Cluster>* clusters, const octomap::OcTree& model,
                              const octomap::OcTree& target, const std::vector<CameraView>& views,
                              const HeadOnConfig& config, const EvidenceRule& rule, int min_cells)
{
  if (views.empty())
    return 0;
  const std::size_t before = clusters->size();
  const int needed = std::max(1, min_cells);
  auto grazed = [&](const Cluster& cluster) {
    if (cluster.kind != Kind::Missing || cluster.cells.empty())
      return false;
    int head_on = 0;
    for (const Cell& cell : cluster.cells)
      if (seenHeadOn(cell, model, target, views, config, rule) && ++head_on >= needed)
        return false;
    return true;
  };
  clusters->erase(std::remove_if(clusters->begin(), clusters->end(), grazed), clusters->end());
  return before - clusters->size();
}

std::size_t dropWeaklyFreeExceeding(std::vector<Cluster>* clusters, const octomap::OcTree& model,
                                    double firm_free_max_probability, double min_fraction)
{
  return dropWeaklyFreeExceedingIn(clusters, model, firm_free_max_probability, min_fraction);
}

}  // namespace spatial_change_detection
