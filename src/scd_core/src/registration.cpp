// Target-to-model registration: point-to-point ICP on occupied cell centres, nearest-neighbour
// resampling. Cost: O(N * 27) per iteration for N occupied cells (hash lookups), and one tree
// search per finest voxel of the resampled region.
#include "scd_core/registration.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

namespace spatial_change_detection
{
namespace
{
constexpr int kMaxIterations = 20;
constexpr std::size_t kMinPairs = 50;
constexpr double kPairReachVoxels = 1.5;
/// Below this largest displacement (in voxels) the target is used as it is.
constexpr double kNegligibleVoxels = 0.05;

using Mat3 = std::array<double, 9>;

Vec3 mul(const Mat3& m, const Vec3& v)
{
  return { { m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
             m[6] * v[0] + m[7] * v[1] + m[8] * v[2] } };
}

Mat3 mul(const Mat3& a, const Mat3& b)
{
  Mat3 out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out[3 * r + c] = a[3 * r] * b[c] + a[3 * r + 1] * b[3 + c] + a[3 * r + 2] * b[6 + c];
  return out;
}

/// Rotation by the vector w (axis * angle), Rodrigues.
Mat3 rotationOf(const Vec3& w)
{
  const double angle = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (angle < 1e-15)
    return { { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  const double x = w[0] / angle, y = w[1] / angle, z = w[2] / angle;
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return { { t * x * x + c, t * x * y - s * z, t * x * z + s * y, t * x * y + s * z, t * y * y + c, t * y * z - s * x,
             t * x * z - s * y, t * y * z + s * x, t * z * z + c } };
}

/// Solves the symmetric 6x6 system a x = b (Gaussian elimination, partial pivoting); a small
/// ridge keeps directions no surface constrains (e.g. along a single plane) at zero motion.
std::array<double, 6> solve6(std::array<double, 36> a, std::array<double, 6> b)
{
  double trace = 0;
  for (int i = 0; i < 6; ++i)
    trace += a[7 * i];
  for (int i = 0; i < 6; ++i)
    a[7 * i] += 1e-6 * trace + 1e-12;
  for (int col = 0; col < 6; ++col)
  {
    int pivot = col;
    for (int r = col + 1; r < 6; ++r)
      if (std::abs(a[6 * r + col]) > std::abs(a[6 * pivot + col]))
        pivot = r;
    for (int c = 0; c < 6; ++c)
      std::swap(a[6 * col + c], a[6 * pivot + c]);
    std::swap(b[col], b[pivot]);
    for (int r = col + 1; r < 6; ++r)
    {
      const double f = a[6 * r + col] / a[6 * col + col];
      for (int c = col; c < 6; ++c)
        a[6 * r + c] -= f * a[6 * col + c];
      b[r] -= f * b[col];
    }
  }
  std::array<double, 6> x{};
  for (int r = 5; r >= 0; --r)
  {
    double sum = b[r];
    for (int c = r + 1; c < 6; ++c)
      sum -= a[6 * r + c] * x[c];
    x[r] = sum / a[6 * r + r];
  }
  return x;
}

/// Finest-voxel key packed into 64 bits.
std::uint64_t packKey(std::int64_t x, std::int64_t y, std::int64_t z)
{
  return (static_cast<std::uint64_t>(x & 0x1FFFFF) << 42) | (static_cast<std::uint64_t>(y & 0x1FFFFF) << 21) |
         static_cast<std::uint64_t>(z & 0x1FFFFF);
}

/// Unit eigenvector of the smallest eigenvalue of a symmetric 3x3 matrix (cyclic Jacobi).
Vec3 smallestEigenvector(Mat3 a)
{
  Mat3 v{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  for (int sweep = 0; sweep < 30; ++sweep)
  {
    const double off = a[1] * a[1] + a[2] * a[2] + a[5] * a[5];
    if (off < 1e-30)
      break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q)
      {
        const double apq = a[3 * p + q];
        if (std::abs(apq) < 1e-300)
          continue;
        const double theta = (a[3 * q + q] - a[3 * p + p]) / (2 * apq);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 3; ++k)  // a = J^T a J
        {
          const double akp = a[3 * k + p], akq = a[3 * k + q];
          a[3 * k + p] = c * akp - s * akq;
          a[3 * k + q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k)
        {
          const double apk = a[3 * p + k], aqk = a[3 * q + k];
          a[3 * p + k] = c * apk - s * aqk;
          a[3 * q + k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k)
        {
          const double vkp = v[3 * k + p], vkq = v[3 * k + q];
          v[3 * k + p] = c * vkp - s * vkq;
          v[3 * k + q] = s * vkp + c * vkq;
        }
      }
  }
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (a[4 * i] < a[4 * best])
      best = i;
  return { { v[best], v[3 + best], v[6 + best] } };
}

struct Surfel
{
  Vec3 centre;
  Vec3 normal;
};

struct CentreGrid
{
  double resolution;
  std::unordered_map<std::uint64_t, Surfel> centres;

  std::array<std::int64_t, 3> voxelOf(const Vec3& p) const
  {
    return { { static_cast<std::int64_t>(std::floor(p[0] / resolution)) + (1 << 15),
               static_cast<std::int64_t>(std::floor(p[1] / resolution)) + (1 << 15),
               static_cast<std::int64_t>(std::floor(p[2] / resolution)) + (1 << 15) } };
  }

  /// Nearest stored centre within reach of p; false if none.
  /// Each centre's normal: the least-variance direction of the occupied centres around it
  /// (its 27-neighbourhood); a centre without neighbours keeps a zero normal (not used).
  void computeNormals()
  {
    for (auto& entry : centres)
    {
      const Vec3& c = entry.second.centre;
      const auto v = voxelOf(c);
      std::vector<Vec3> near;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz)
          {
            const auto it = centres.find(packKey(v[0] + dx, v[1] + dy, v[2] + dz));
            if (it != centres.end())
              near.push_back(it->second.centre);
          }
      entry.second.normal = { { 0, 0, 0 } };
      if (near.size() < 3)
        continue;
      Vec3 mean{ { 0, 0, 0 } };
      for (const Vec3& q : near)
        for (int i = 0; i < 3; ++i)
          mean[i] += q[i] / static_cast<double>(near.size());
      Mat3 cov{};
      for (const Vec3& q : near)
        for (int r = 0; r < 3; ++r)
          for (int k = 0; k < 3; ++k)
            cov[3 * r + k] += (q[r] - mean[r]) * (q[k] - mean[k]);
      entry.second.normal = smallestEigenvector(cov);
    }
  }

  bool nearest(const Vec3& p, double reach, Surfel* out) const
  {
    const auto v = voxelOf(p);
    double best = reach * reach;
    bool found = false;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
          const auto it = centres.find(packKey(v[0] + dx, v[1] + dy, v[2] + dz));
          if (it == centres.end())
            continue;
          const Vec3& q = it->second.centre;
          const double d = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
          if (d <= best)
          {
            best = d;
            *out = it->second;
            found = true;
          }
        }
    return found;
  }
};

std::vector<Vec3> centresOf(const std::vector<Cell>& cells, double resolution)
{
  std::vector<Vec3> out;
  out.reserve(cells.size());
  for (const Cell& cell : cells)
    out.push_back(cell.box(resolution).center());
  return out;
}

/// Largest displacement of the corners of `box` under t [m].
double largestShift(const RigidTransform& t, const BoundingBox& box)
{
  double worst = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    Vec3 p;
    for (int i = 0; i < 3; ++i)
      p[i] = (corner >> i) & 1 ? box.max()[i] : box.min()[i];
    const Vec3 q = t.apply(p);
    worst = std::max(worst, std::sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) +
                                      (q[2] - p[2]) * (q[2] - p[2])));
  }
  return worst;
}

BoundingBox metricBounds(const octomap::OcTree& tree)
{
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  return BoundingBox::fromMinMax({ { x0, y0, z0 } }, { { x1, y1, z1 } });
}

/// One Gauss-Newton step on the current pairs: the increment, the pair count and the RMS.
bool icpStep(const std::vector<Vec3>& moving, const CentreGrid& fixed, double reach, RigidTransform* increment,
             std::size_t* pairs, double* rms)
{
  std::vector<std::pair<Vec3, Surfel>> matched;
  matched.reserve(moving.size());
  Vec3 centroid{ { 0, 0, 0 } };
  for (const Vec3& p : moving)
  {
    Surfel q;
    if (fixed.nearest(p, reach, &q) && (q.normal[0] != 0 || q.normal[1] != 0 || q.normal[2] != 0))
    {
      matched.emplace_back(p, q);
      for (int i = 0; i < 3; ++i)
        centroid[i] += p[i];
    }
  }
  *pairs = matched.size();
  if (matched.size() < kMinPairs)
    return false;
  for (double& c : centroid)
    c /= static_cast<double>(matched.size());
  std::array<double, 36> jtj{};
  std::array<double, 6> jte{};
  double squared = 0;
  for (const auto& pq : matched)
  {
    const Vec3 a{ { pq.first[0] - centroid[0], pq.first[1] - centroid[1], pq.first[2] - centroid[2] } };
    const Vec3& q = pq.second.centre;
    const Vec3& n = pq.second.normal;
    // Point-to-plane: e = n . (p - q); d e / d(w, t) = (a x n, n). Sliding along a surface
    // costs nothing, so the many in-plane pairs of floors and shelves do not pin the estimate.
    const double e = n[0] * (pq.first[0] - q[0]) + n[1] * (pq.first[1] - q[1]) + n[2] * (pq.first[2] - q[2]);
    squared += e * e;
    const double row[6] = { a[1] * n[2] - a[2] * n[1], a[2] * n[0] - a[0] * n[2], a[0] * n[1] - a[1] * n[0],
                            n[0], n[1], n[2] };
    for (int i = 0; i < 6; ++i)
    {
      jte[i] -= row[i] * e;
      for (int j = 0; j < 6; ++j)
        jtj[6 * i + j] += row[i] * row[j];
    }
  }
  *rms = std::sqrt(squared / static_cast<double>(matched.size()));
  const std::array<double, 6> x = solve6(jtj, jte);
  increment->rotation = rotationOf({ { x[0], x[1], x[2] } });
  const Vec3 rc = mul(increment->rotation, centroid);
  for (int i = 0; i < 3; ++i)
    increment->translation[i] = centroid[i] - rc[i] + x[3 + i];
  return true;
}
}  // namespace

Vec3 RigidTransform::apply(const Vec3& p) const
{
  const Vec3 r = mul(rotation, p);
  return { { r[0] + translation[0], r[1] + translation[1], r[2] + translation[2] } };
}

RigidTransform RigidTransform::inverse() const
{
  RigidTransform out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out.rotation[3 * r + c] = rotation[3 * c + r];
  const Vec3 t = mul(out.rotation, translation);
  out.translation = { { -t[0], -t[1], -t[2] } };
  return out;
}

RigidTransform RigidTransform::compose(const RigidTransform& other) const
{
  RigidTransform out;
  out.rotation = mul(rotation, other.rotation);
  out.translation = apply(other.translation);
  return out;
}

Vec3 RigidTransform::rpy() const
{
  const Mat3& m = rotation;
  return { { std::atan2(m[7], m[8]), std::asin(std::max(-1.0, std::min(1.0, -m[6]))), std::atan2(m[3], m[0]) } };
}

Registration estimateRegistration(const octomap::OcTree& model, const octomap::OcTree& target, const BoundingBox* clip,
                                  const EvidenceRule& rule, double max_shift_m)
{
  Registration result;
  const double resolution = model.getResolution();
  CentreGrid fixed{ resolution, {} };
  for (const Vec3& c : centresOf(occupiedCells(model, clip, rule), resolution))
    fixed.centres.emplace(packKey(fixed.voxelOf(c)[0], fixed.voxelOf(c)[1], fixed.voxelOf(c)[2]),
                          Surfel{ c, { { 0, 0, 0 } } });
  fixed.computeNormals();
  const std::vector<Vec3> source = centresOf(occupiedCells(target, clip, rule), resolution);
  const double reach = kPairReachVoxels * resolution;
  RigidTransform estimate;
  std::vector<Vec3> moving = source;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration)
  {
    RigidTransform increment;
    double rms = 0;
    if (!icpStep(moving, fixed, reach, &increment, &result.correspondences, &rms))
    {
      result.note = "too few occupied cell pairs (" + std::to_string(result.correspondences) + ")";
      return result;
    }
    if (iteration == 0)
      result.rms_before_m = rms;
    result.rms_after_m = rms;
    result.iterations = iteration + 1;
    estimate = increment.compose(estimate);
    for (std::size_t i = 0; i < source.size(); ++i)
      moving[i] = estimate.apply(source[i]);
    if (largestShift(increment, clip ? *clip : metricBounds(target)) < 1e-3 * resolution)
      break;
  }
  result.target_to_model = estimate;
  const double shift = largestShift(estimate, clip ? *clip : metricBounds(target));
  if (shift > max_shift_m)
    result.note = "estimate moves the compared space by " + std::to_string(shift) + " m > registration_max_shift_m";
  else if (shift < kNegligibleVoxels * resolution)
    result.note = "negligible offset";
  else
    result.applied = true;
  if (!result.applied)
    result.target_to_model = RigidTransform{};
  return result;
}

std::unique_ptr<octomap::OcTree> resampleTree(const octomap::OcTree& target, const RigidTransform& target_to_model,
                                              const BoundingBox& region)
{
  auto out = std::make_unique<octomap::OcTree>(target.getResolution());
  out->setOccupancyThres(target.getOccupancyThres());
  out->setProbHit(target.getProbHit());
  out->setProbMiss(target.getProbMiss());
  out->setClampingThresMin(target.getClampingThresMin());
  out->setClampingThresMax(target.getClampingThresMax());
  octomap::OcTreeKey lo, hi;
  if (!out->coordToKeyChecked(octomap::point3d(region.min()[0], region.min()[1], region.min()[2]), lo) ||
      !out->coordToKeyChecked(octomap::point3d(region.max()[0], region.max()[1], region.max()[2]), hi))
    return out;
  const RigidTransform back = target_to_model.inverse();
  octomap::OcTreeKey key;
  for (unsigned x = lo[0]; x <= hi[0]; ++x)
    for (unsigned y = lo[1]; y <= hi[1]; ++y)
      for (unsigned z = lo[2]; z <= hi[2]; ++z)
      {
        key[0] = static_cast<octomap::key_type>(x);
        key[1] = static_cast<octomap::key_type>(y);
        key[2] = static_cast<octomap::key_type>(z);
        const octomap::point3d c = out->keyToCoord(key);
        const Vec3 s = back.apply({ { c.x(), c.y(), c.z() } });
        const octomap::OcTreeNode* node = target.search(s[0], s[1], s[2]);
        if (node)
          out->setNodeValue(key, node->getLogOdds(), true);
      }
  out->updateInnerOccupancy();
  out->prune();
  return out;
}

}  // namespace spatial_change_detection
