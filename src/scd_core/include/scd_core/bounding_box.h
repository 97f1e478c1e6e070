/**
 * @file bounding_box.h
 * @brief Axis-aligned box: the dissertation's ClassBoundingBox (octree cells, regions, searchable
 *        space). ROS-free.
 */
#ifndef SCD_CORE_BOUNDING_BOX_H
#define SCD_CORE_BOUNDING_BOX_H

#include <array>
#include <string>

namespace spatial_change_detection
{
using Vec3 = std::array<double, 3>;

/// Free/occupied state of a region (unused for plain boxes).
enum class BoxState
{
  Free,
  Occupied
};

/// Slack for comparisons of coordinates [m]: absorbs rounding, far below any voxel size.
constexpr double kGeometryEpsilonM = 1e-9;

/**
 * An axis-aligned box given by centre and size [m]. Interior overlap and touch tests use
 * kGeometryEpsilonM so that grid-aligned boxes sharing a face are "touching", not "overlapping".
 */
class BoundingBox
{
public:
  BoundingBox() = default;
  /// @param center [m]  @param size edge lengths [m] (callers validate > 0)
  BoundingBox(const Vec3& center, const Vec3& size, BoxState state = BoxState::Free);
  /// Box from its corners [m]; min must be below max on every axis.
  static BoundingBox fromMinMax(const Vec3& min, const Vec3& max, BoxState state = BoxState::Free);

  const Vec3& center() const { return center_; }
  const Vec3& size() const { return size_; }
  Vec3 min() const;
  Vec3 max() const;
  /// [m^3]
  double volume() const { return size_[0] * size_[1] * size_[2]; }
  BoxState state() const { return state_; }
  void setState(BoxState state) { state_ = state; }

  /// True if the interiors intersect (shared faces only do not count).
  bool overlaps(const BoundingBox& other) const;
  /// True if `other` lies entirely inside this box.
  bool contains(const BoundingBox& other) const;
  bool containsPoint(const Vec3& point) const;
  /**
   * The dissertation's neighbour rule (eq. 4.2/4.3): touching or overlapping on every axis,
   * |centre difference| <= (size1 + size2) / 2 + tolerance_m.
   */
  bool isNeighbour(const BoundingBox& other, double tolerance_m) const;
  /// Intersection; false if the interiors do not intersect.
  bool intersection(const BoundingBox& other, BoundingBox* out) const;

private:
  Vec3 center_{ { 0.0, 0.0, 0.0 } };
  Vec3 size_{ { 0.0, 0.0, 0.0 } };
  BoxState state_ = BoxState::Free;
};

/// "free" / "occupied"
std::string toString(BoxState state);
/// Parses "free" / "occupied"; false for anything else.
bool parseBoxState(const std::string& text, BoxState* state);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_BOUNDING_BOX_H
