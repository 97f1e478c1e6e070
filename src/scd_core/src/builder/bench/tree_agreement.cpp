#include "tree_agreement.h"

namespace bench
{
namespace
{
/** 0 unknown, 1 free, 2 occupied. */
int state(const octomap::OcTree& t, const octomap::OcTreeNode* n)
{
  return n == nullptr ? 0 : (t.isNodeOccupied(n) ? 2 : 1);
}

double iou(std::size_t both, std::size_t a, std::size_t b)
{
  const std::size_t either = a + b - both;
  return either == 0 ? 1. : double(both) / double(either);
}
}  // namespace

Agreement compareInBox(const octomap::OcTree& a, const octomap::OcTree& b, const octomap::point3d& lo,
                       const octomap::point3d& hi)
{
  Agreement r;
  const octomap::OcTreeKey klo = a.coordToKey(lo), khi = a.coordToKey(hi);
  std::size_t occ[3] = { 0, 0, 0 }, fre[3] = { 0, 0, 0 };  // a, b, both
  octomap::OcTreeKey k;
  for (unsigned x = klo[0]; x <= khi[0]; ++x)
    for (unsigned y = klo[1]; y <= khi[1]; ++y)
      for (unsigned z = klo[2]; z <= khi[2]; ++z)
      {
        k = octomap::OcTreeKey(x, y, z);
        const octomap::OcTreeNode* na = a.search(k);
        const octomap::OcTreeNode* nb = b.search(k);
        const int sa = state(a, na), sb = state(b, nb);
        ++r.voxels;
        if (sa != sb || (na && nb && na->getLogOdds() != nb->getLogOdds()))
          ++r.differing;
        occ[0] += sa == 2;
        occ[1] += sb == 2;
        occ[2] += sa == 2 && sb == 2;
        fre[0] += sa == 1;
        fre[1] += sb == 1;
        fre[2] += sa == 1 && sb == 1;
      }
  r.iou_occupied = iou(occ[2], occ[0], occ[1]);
  r.iou_free = iou(fre[2], fre[0], fre[1]);
  return r;
}
}  // namespace bench
