#pragma once

namespace spatial_change_detection
{
namespace builder
{
/**
 * An octree node's cube in keys: first key per axis and edge length in keys. Bounds are any type
 * with inclusive per-axis keys lo[a], hi[a] (octomap::OcTreeKey or plain arrays).
 */
struct KeyCube
{
  unsigned first[3];
  unsigned size;

  /** The root's cube of a 16-level tree. */
  static KeyCube root() { return KeyCube{ { 0, 0, 0 }, 1u << 16 }; }

  KeyCube child(unsigned i) const
  {
    const unsigned half = size / 2;
    KeyCube c{ { first[0], first[1], first[2] }, half };
    for (unsigned a = 0; a < 3; ++a)
      if (i & (1u << a))  // octomap's child index: bit a = upper half of axis a
        c.first[a] += half;
    return c;
  }
  template <class Bounds>
  bool inside(const Bounds& b) const
  {
    for (unsigned a = 0; a < 3; ++a)
      if (first[a] < b.lo[a] || first[a] + size - 1 > b.hi[a])
        return false;
    return true;
  }
  template <class Bounds>
  bool overlaps(const Bounds& b) const
  {
    for (unsigned a = 0; a < 3; ++a)
      if (first[a] + size - 1 < b.lo[a] || first[a] > b.hi[a])
        return false;
    return true;
  }
};

}  // namespace builder
}  // namespace spatial_change_detection
