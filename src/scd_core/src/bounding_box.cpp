#include "scd_core/bounding_box.h"

#include <algorithm>
#include <cmath>

namespace spatial_change_detection
{
BoundingBox::BoundingBox(const Vec3& center, const Vec3& size, BoxState state)
  : center_(center), size_(size), state_(state)
{
}

BoundingBox BoundingBox::fromMinMax(const Vec3& min, const Vec3& max, BoxState state)
{
  Vec3 center, size;
  for (int i = 0; i < 3; ++i)
  {
    center[i] = 0.5 * (min[i] + max[i]);
    size[i] = max[i] - min[i];
  }
  return BoundingBox(center, size, state);
}

Vec3 BoundingBox::min() const
{
  return { center_[0] - 0.5 * size_[0], center_[1] - 0.5 * size_[1], center_[2] - 0.5 * size_[2] };
}

Vec3 BoundingBox::max() const
{
  return { center_[0] + 0.5 * size_[0], center_[1] + 0.5 * size_[1], center_[2] + 0.5 * size_[2] };
}

bool BoundingBox::overlaps(const BoundingBox& other) const
{
  for (int i = 0; i < 3; ++i)
  {
    const double reach = 0.5 * (size_[i] + other.size_[i]);
    if (std::abs(center_[i] - other.center_[i]) >= reach - kGeometryEpsilonM)
      return false;
  }
  return true;
}

bool BoundingBox::contains(const BoundingBox& other) const
{
  const Vec3 lo = min(), hi = max(), olo = other.min(), ohi = other.max();
  for (int i = 0; i < 3; ++i)
  {
    if (olo[i] < lo[i] - kGeometryEpsilonM || ohi[i] > hi[i] + kGeometryEpsilonM)
      return false;
  }
  return true;
}

bool BoundingBox::containsPoint(const Vec3& point) const
{
  for (int i = 0; i < 3; ++i)
  {
    if (std::abs(point[i] - center_[i]) > 0.5 * size_[i] + kGeometryEpsilonM)
      return false;
  }
  return true;
}

bool BoundingBox::isNeighbour(const BoundingBox& other, double tolerance_m) const
{
  for (int i = 0; i < 3; ++i)
  {
    if (std::abs(center_[i] - other.center_[i]) > 0.5 * (size_[i] + other.size_[i]) + tolerance_m)
      return false;
  }
  return true;
}

bool BoundingBox::intersection(const BoundingBox& other, BoundingBox* out) const
{
  if (!overlaps(other))
    return false;
  const Vec3 lo = min(), hi = max(), olo = other.min(), ohi = other.max();
  Vec3 rlo, rhi;
  for (int i = 0; i < 3; ++i)
  {
    rlo[i] = std::max(lo[i], olo[i]);
    rhi[i] = std::min(hi[i], ohi[i]);
  }
  *out = fromMinMax(rlo, rhi, state_);
  return true;
}

std::string toString(BoxState state)
{
  return state == BoxState::Occupied ? "occupied" : "free";
}

bool parseBoxState(const std::string& text, BoxState* state)
{
  if (text == "free")
    *state = BoxState::Free;
  else if (text == "occupied")
    *state = BoxState::Occupied;
  else
    return false;
  return true;
}

}  // namespace spatial_change_detection
