#include "scd_core/builder/changed_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "key_cube.h"

namespace spatial_change_detection
{
namespace builder
{
namespace
{
// Ray walks may step one voxel past their end at floating-point ties, and the integrator casts to
// voxel centres, not to the points: a little more than that, so the box surely holds every update.
constexpr int kMarginVoxels = 2;
// Boxes are widened to multiples of this many voxels, so nodes this small never straddle them and
// the walks stop above them (on a VGA frame's box at 2 cm: microseconds instead of ~0.3 ms).
constexpr unsigned kAlignVoxels = 8;

void growOver(const octomap::OcTree& tree, const octomap::OcTreeNode* node, const KeyCube& cube, const KeyBounds& box,
              KeyBounds* out)
{
  if (!cube.overlaps(box) || cube.inside(box))
    return;  // leaves inside the box need no growth
  if (!tree.nodeHasChildren(node))
  {
    for (unsigned a = 0; a < 3; ++a)
    {
      out->lo[a] = std::min<unsigned>(out->lo[a], cube.first[a]);
      out->hi[a] = std::max<unsigned>(out->hi[a], cube.first[a] + cube.size - 1);
    }
    return;
  }
  if (cube.size / 2 <= kAlignVoxels)
    return;  // children this small never straddle an aligned box
  for (unsigned pos = 0; pos < 8; ++pos)
    if (tree.nodeChildExists(node, pos))
      growOver(tree, tree.getNodeChild(node, pos), cube.child(pos), box, out);
}

octomap::key_type clampKey(double key)
{
  return static_cast<octomap::key_type>(std::min(65535.0, std::max(0.0, key)));
}
}  // namespace

bool KeyBounds::contains(const KeyBounds& other) const
{
  for (unsigned a = 0; a < 3; ++a)
    if (other.lo[a] < lo[a] || other.hi[a] > hi[a])
      return false;
  return true;
}

double KeyBounds::volume() const
{
  double v = 1.0;
  for (unsigned a = 0; a < 3; ++a)
    v *= double(hi[a]) - double(lo[a]) + 1.0;
  return v;
}

KeyBounds KeyBounds::unite(const KeyBounds& a, const KeyBounds& b)
{
  KeyBounds u;
  for (unsigned i = 0; i < 3; ++i)
  {
    u.lo[i] = std::min(a.lo[i], b.lo[i]);
    u.hi[i] = std::max(a.hi[i], b.hi[i]);
  }
  return u;
}

KeyBounds growToLeaves(const octomap::OcTree& tree, const KeyBounds& box)
{
  KeyBounds out = box;
  for (unsigned a = 0; a < 3; ++a)
  {
    out.lo[a] = static_cast<octomap::key_type>(out.lo[a] & ~(kAlignVoxels - 1));
    out.hi[a] = static_cast<octomap::key_type>(out.hi[a] | (kAlignVoxels - 1));
  }
  const KeyBounds aligned = out;
  if (tree.getRoot())
    growOver(tree, tree.getRoot(), KeyCube::root(), aligned, &out);
  return out;
}

AxisBox toMetres(const octomap::OcTree& tree, const KeyBounds& box)
{
  const double half = 0.5 * tree.getResolution();
  AxisBox out;
  for (unsigned a = 0; a < 3; ++a)
  {
    out.min(a) = float(tree.keyToCoord(box.lo[a]) - half);
    out.max(a) = float(tree.keyToCoord(box.hi[a]) + half);
  }
  return out;
}

ChangedBoundsTracker::ChangedBoundsTracker(std::size_t max_boxes) : max_boxes_(std::max<std::size_t>(1, max_boxes))
{
}

void ChangedBoundsTracker::beforeScan(const octomap::Pointcloud& points_world, const octomap::point3d& origin,
                                      const IntegratorConfig& config, const octomap::OcTree& tree)
{
  pending_valid_ = false;
  if (!std::isfinite(origin.x()) || !std::isfinite(origin.y()) || !std::isfinite(origin.z()))
    return;  // integrate() refuses it and leaves the tree alone
  float lo[3] = { origin.x(), origin.y(), origin.z() }, hi[3] = { lo[0], lo[1], lo[2] };
  const double range = config.sensor_model.max_range_m;
  const float range2 = float(range * range);
  const float limit = float(32768.0 * tree.getResolution());  // the tree's coordinate range
  for (const octomap::point3d& p : points_world)
  {
    // false for NaN and inf too: points the integrator skips as well
    if (!(std::fabs(p.x()) < limit && std::fabs(p.y()) < limit && std::fabs(p.z()) < limit))
      continue;
    octomap::point3d end = p;
    if (range >= 0.0)
    {
      const octomap::point3d d = p - origin;
      const float length2 = d.x() * d.x() + d.y() * d.y() + d.z() * d.z();
      if (length2 > range2)
        end = origin + d * float(range / std::sqrt(double(length2)));
    }
    for (unsigned a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], end(a));
      hi[a] = std::max(hi[a], end(a));
    }
  }
  const double factor = 1.0 / tree.getResolution();
  for (unsigned a = 0; a < 3; ++a)
  {
    double key_lo = std::floor(lo[a] * factor) + 32768.0 - kMarginVoxels;
    double key_hi = std::floor(hi[a] * factor) + 32768.0 + kMarginVoxels;
    if (config.crop)
    {
      // Nothing outside the crop box is updated (one voxel of slack for its key rounding).
      key_lo = std::max(key_lo, std::floor(double(config.crop->min(a)) * factor) + 32768.0 - 1.0);
      key_hi = std::min(key_hi, std::floor(double(config.crop->max(a)) * factor) + 32768.0 + 1.0);
    }
    if (key_lo > key_hi || key_hi < 0.0 || key_lo > 65535.0)
      return;  // the scan cannot touch the tree
    pending_.lo[a] = clampKey(key_lo);
    pending_.hi[a] = clampKey(key_hi);
  }
  touched_ = pending_;
  pending_ = growToLeaves(tree, touched_);
  pending_valid_ = true;
}

void ChangedBoundsTracker::afterScan(const octomap::OcTree& tree, bool integrated)
{
  if (pending_valid_ && integrated)
    add(KeyBounds::unite(pending_, growToLeaves(tree, touched_)));
  pending_valid_ = false;
}

std::vector<KeyBounds> ChangedBoundsTracker::take(bool* all)
{
  *all = all_;
  all_ = false;
  std::vector<KeyBounds> out;
  out.swap(boxes_);
  return out;
}

void ChangedBoundsTracker::add(const KeyBounds& box)
{
  for (const KeyBounds& b : boxes_)
    if (b.contains(box))
      return;
  boxes_.erase(std::remove_if(boxes_.begin(), boxes_.end(), [&](const KeyBounds& b) { return box.contains(b); }),
               boxes_.end());
  boxes_.push_back(box);
  while (boxes_.size() > max_boxes_)
  {
    // Merge the pair whose union adds the least volume: nearby scans of a pass overlap most.
    std::size_t best_i = 0, best_j = 1;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < boxes_.size(); ++i)
      for (std::size_t j = i + 1; j < boxes_.size(); ++j)
      {
        const double added = KeyBounds::unite(boxes_[i], boxes_[j]).volume() - boxes_[i].volume() - boxes_[j].volume();
        if (added < best)
        {
          best = added;
          best_i = i;
          best_j = j;
        }
      }
    boxes_[best_i] = KeyBounds::unite(boxes_[best_i], boxes_[best_j]);
    boxes_.erase(boxes_.begin() + static_cast<std::ptrdiff_t>(best_j));
  }
}

}  // namespace builder
}  // namespace spatial_change_detection
