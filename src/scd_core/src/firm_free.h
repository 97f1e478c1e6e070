#pragma once

// The firm-free test on exceeding clusters, for either tree type (octomap::OcTree and
// CompactOcTree), so the full, the incremental and the node's comparisons drop the same clusters.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "scd_core/cell.h"
#include "scd_core/types.h"

namespace spatial_change_detection
{
/// Fraction of the cluster's volume whose model leaf is free with log-odds <= firm_max_log_odds
/// (unknown space is not firm), counted per leaf-size voxel of its cells.
template <class Tree>
double firmlyFreeFraction(const Cluster& cluster, const Tree& model, float firm_max_log_odds)
{
  const double res = model.getResolution();
  std::size_t firm = 0, total = 0;
  for (const Cell& cell : cluster.cells)
  {
    const Vec3 lo = cell.box(res).min();
    const int side = 1 << (kMaxDepth - cell.depth);  // leaf-size voxels per axis
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < side; ++k, ++total)
        {
          const auto* leaf = model.search(lo[0] + (i + 0.5) * res, lo[1] + (j + 0.5) * res, lo[2] + (k + 0.5) * res);
          firm += leaf && !model.isNodeOccupied(leaf) && leaf->getLogOdds() <= firm_max_log_odds;
        }
  }
  return total ? static_cast<double>(firm) / total : 0.0;
}

/// Drops the exceeding clusters (with cells) of which less than `min_fraction` lies where the
/// model's free claim is firm (probability <= firm_free_max_probability); 0 drops nothing.
/// @return the number dropped.
template <class Tree>
std::size_t dropWeaklyFreeExceedingIn(std::vector<Cluster>* clusters, const Tree& model,
                                      double firm_free_max_probability, double min_fraction)
{
  if (!(min_fraction > 0.0))
    return 0;
  const float firm_max = EvidenceRule::fromProbabilities(firm_free_max_probability, 0.0).free_max_log_odds;
  const std::size_t before = clusters->size();
  auto weak = [&](const Cluster& cluster) {
    return cluster.kind == Kind::Exceeding && !cluster.cells.empty() &&
           firmlyFreeFraction(cluster, model, firm_max) < min_fraction;
  };
  clusters->erase(std::remove_if(clusters->begin(), clusters->end(), weak), clusters->end());
  return before - clusters->size();
}

}  // namespace spatial_change_detection
