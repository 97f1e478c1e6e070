#pragma once

// Pieces of one object: clusters of one kind whose extent growth (extent_growth.h) reached each
// other's cells are reported as one cluster.

#include <cstddef>
#include <iterator>
#include <numeric>
#include <utility>
#include <vector>

#include "clusters.h"
#include "extent_growth.h"
#include "scd_core/types.h"

namespace spatial_change_detection
{
/**
 * Merges the clusters in [begin, end) of *clusters (one kind) where the growth of one touched a
 * cell of another (owner: cellOwners() of the range; touched[i - begin]: the other clusters'
 * cells cluster i's growth reached): an
 * object an occluder (a rack post in front) split into pieces that its own seen surface joins.
 * A merged cluster has the union of the cells (volume and cell mean recomputed) and of the
 * grown bounds; its extent centre is still to be set. Order kept (first member's place).
 */
inline void mergeTouchingPieces(std::vector<Cluster>* clusters, std::size_t begin, std::size_t end,
                                const KeyOwners& owner, const std::vector<KeySet>& touched, double resolution)
{
  const std::size_t n = end - begin;
  std::vector<std::size_t> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&root](std::size_t i) {
    while (root[i] != i)
      i = root[i] = root[root[i]];
    return i;
  };
  bool merged = false;
  for (std::size_t i = 0; i < n; ++i)
    for (const octomap::OcTreeKey& key : touched[i])
    {
      const std::size_t* other = owner.find(key);
      if (!other || find(*other) == find(i))
        continue;
      root[std::max(find(i), find(*other))] = std::min(find(i), find(*other));
      merged = true;
    }
  if (!merged)
    return;
  std::vector<Cluster> out;
  std::vector<std::size_t> slot(n, n);  // output index of each root
  for (std::size_t i = 0; i < n; ++i)
  {
    Cluster& piece = (*clusters)[begin + i];
    const std::size_t r = find(i);
    if (slot[r] == n)
    {
      slot[r] = out.size();
      out.push_back(std::move(piece));
      continue;
    }
    Cluster& into = out[slot[r]];
    Vec3 lo = into.min, hi = into.max;
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], piece.min[a]);
      hi[a] = std::max(hi[a], piece.max[a]);
    }
    std::vector<Cell> cells = std::move(into.cells);
    cells.insert(cells.end(), piece.cells.begin(), piece.cells.end());
    into = makeCluster(into.kind, std::move(cells), resolution);
    into.min = lo;
    into.max = hi;
  }
  clusters->erase(clusters->begin() + begin, clusters->begin() + end);
  clusters->insert(clusters->begin() + begin, std::make_move_iterator(out.begin()), std::make_move_iterator(out.end()));
}

}  // namespace spatial_change_detection
