#include "tree_agreement.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <vector>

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

namespace
{
/** Packed max-depth keys of the tree's occupied and free leaves, sorted. */
void leafKeys(const octomap::OcTree& t, std::vector<std::uint64_t>* occ, std::vector<std::uint64_t>* fre)
{
  for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it)
  {
    std::vector<std::uint64_t>* out = t.isNodeOccupied(*it) ? occ : fre;
    const unsigned edge = 1u << (t.getTreeDepth() - it.getDepth());
    // A leaf's key is its centre key; its voxels start edge/2 below it (edge 1: the key itself).
    const octomap::OcTreeKey k = it.getKey();
    const unsigned lo[3] = { k[0] - edge / 2, k[1] - edge / 2, k[2] - edge / 2 };
    for (unsigned z = 0; z < edge; ++z)
      for (unsigned y = 0; y < edge; ++y)
        for (unsigned x = 0; x < edge; ++x)
          out->push_back(std::uint64_t(lo[0] + x) | (std::uint64_t(lo[1] + y) << 16) |
                         (std::uint64_t(lo[2] + z) << 32));
  }
  std::sort(occ->begin(), occ->end());
  std::sort(fre->begin(), fre->end());
}

std::size_t common(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b)
{
  std::size_t n = 0;
  for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();)
  {
    if (a[i] < b[j])
      ++i;
    else if (b[j] < a[i])
      ++j;
    else
      ++n, ++i, ++j;
  }
  return n;
}
}  // namespace

Agreement compareWhole(const octomap::OcTree& a, const octomap::OcTree& b)
{
  std::vector<std::uint64_t> occ_a, fre_a, occ_b, fre_b;
  leafKeys(a, &occ_a, &fre_a);
  leafKeys(b, &occ_b, &fre_b);
  Agreement r;
  r.voxels = occ_a.size() + fre_a.size();
  r.iou_occupied = iou(common(occ_a, occ_b), occ_a.size(), occ_b.size());
  const std::size_t both_free = common(fre_a, fre_b);
  r.iou_free = iou(both_free, fre_a.size(), fre_b.size());
  r.free_only_a = fre_a.size() - both_free;
  r.free_only_b = fre_b.size() - both_free;
  return r;
}
}  // namespace bench
