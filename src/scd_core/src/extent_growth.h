#pragma once

// The extent of a cluster's object beyond its inconsistent cells (DetectionConfig::
// extent_growth_max_m), for either tree type (octomap::OcTree and CompactOcTree), so the full and
// the incremental comparisons report the same bounds.

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <octomap/OcTreeKey.h>

#include "scd_core/cell.h"
#include "scd_core/types.h"

namespace spatial_change_detection
{
/// OctoMap's key of the voxel whose lower corner is 0 (16-level trees).
constexpr int kLeafKeyOffset = 32768;

/// Leaf voxels a growth of `max_m` covers at `resolution` (whole voxels, decimal rounding kept).
inline int extentGrowthSteps(double max_m, double resolution)
{
  return max_m > 0.0 ? static_cast<int>(std::floor(max_m / resolution + 1e-6)) : 0;
}

using KeySet = std::unordered_set<octomap::OcTreeKey, octomap::OcTreeKey::KeyHash>;

/// The keys of the leaf voxels of the cells, each also put in seen.
inline std::vector<octomap::OcTreeKey> leafKeys(const std::vector<Cell>& cells, KeySet* seen)
{
  std::vector<octomap::OcTreeKey> keys;
  for (const Cell& cell : cells)
  {
    const octomap::OcTreeKey lo = cell.minKey();
    const int side = 1 << (kMaxDepth - cell.depth);
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < side; ++k)
        {
          const octomap::OcTreeKey key(lo[0] + i, lo[1] + j, lo[2] + k);
          if (seen->insert(key).second)
            keys.push_back(key);
        }
  }
  return keys;
}

/// What the growth may pass: own evidence of occupied space that the other tree does not hold
/// occupied and that is no cell of another cluster of the kind.
struct GrowthRule
{
  float own_min_log_odds;  ///< own leaf log-odds >= this
  int max_steps;           ///< voxels past the cells, at most
};

/// Leaf key -> index (from `begin`) of the cluster in [begin, end) whose cells hold it.
using KeyOwners = std::unordered_map<octomap::OcTreeKey, std::size_t, octomap::OcTreeKey::KeyHash>;

inline KeyOwners cellOwners(const std::vector<Cluster>& clusters, std::size_t begin, std::size_t end)
{
  KeyOwners owners;
  for (std::size_t i = begin; i < end; ++i)
  {
    KeySet keys;
    for (const octomap::OcTreeKey& key : leafKeys(clusters[i].cells, &keys))
      owners[key] = i - begin;
  }
  return owners;
}

/// True if the growth of cluster `self` may take the leaf voxel at key n; *piece if n is a cell
/// of another cluster of the kind (the growth stops there: a piece of the same object, maybe).
/// What passes besides unseen space: the band the tolerance ring vetoed beside an unchanged
/// surface, and inconsistent cells the filters dropped (specks, outside the searchable box).
template <class Tree>
bool mayGrowInto(const Tree& own, const Tree& other, const octomap::OcTreeKey& key, const GrowthRule& rule,
                 const KeyOwners& owners, std::size_t self, bool* piece)
{
  const auto owner = owners.find(key);
  *piece = owner != owners.end() && owner->second != self;
  if (*piece)
    return false;
  const auto* mine = own.search(key);
  if (!mine || !own.isNodeOccupied(mine) || mine->getLogOdds() < rule.own_min_log_odds)
    return false;
  const auto* theirs = other.search(key);
  return !theirs || !other.isNodeOccupied(theirs);
}

/**
 * Widens cluster->min/max over the leaf voxels reachable from its cells (26-neighbours, at most
 * rule.max_steps voxels away, and at most the cells' largest side) that mayGrowInto() allows:
 * the rest of the object's seen surface that the comparison did not call inconsistent (surface
 * the other recording never observed, the band the tolerance ring vetoed beside an unchanged
 * surface); `self` is the cluster's index in `owners`, `touched` gets the other clusters' cells
 * the growth reached. Only within the cells' height: the front face a camera sees spans the object's height (the support rule of
 * setExtentCenter then takes the bottom down), while a fixture shifted by the calibration error
 * (a rack post, occupied in one tree, free in the other beside it) would lead the growth up or
 * down along it. Cells, volume and centre unchanged.
 */
template <class Tree>
void growExtent(Cluster* cluster, const Tree& own, const Tree& other, const GrowthRule& rule, const KeyOwners& owners,
                std::size_t self, KeySet* touched)
{
  const double res = own.getResolution();
  // An object is seldom deeper than it is wide: the growth never exceeds the cells' largest side.
  const double largest = std::max({ cluster->max[0] - cluster->min[0], cluster->max[1] - cluster->min[1],
                                    cluster->max[2] - cluster->min[2] });
  const int max_steps = std::min(rule.max_steps, static_cast<int>(std::floor(largest / res + 1e-6)));
  if (max_steps <= 0 || cluster->cells.empty())
    return;
  KeySet seen;
  std::vector<octomap::OcTreeKey> frontier = leafKeys(cluster->cells, &seen);
  const int bottom = static_cast<int>(std::lround(cluster->min[2] / res)) + kLeafKeyOffset;
  const int top = static_cast<int>(std::lround(cluster->max[2] / res)) + kLeafKeyOffset - 1;
  std::array<int, 3> lo_key{ { 65535, 65535, 65535 } }, hi_key{ { -1, -1, -1 } };
  for (int step = 0; step < max_steps && !frontier.empty(); ++step)
  {
    std::vector<octomap::OcTreeKey> next;
    for (const octomap::OcTreeKey& key : frontier)
      for (int d = 0; d < 27; ++d)
      {
        const std::array<int, 3> n{ { key[0] + d % 3 - 1, key[1] + d / 3 % 3 - 1, key[2] + d / 9 - 1 } };
        if (d == 13 || n[2] < bottom || n[2] > top || *std::min_element(n.begin(), n.end()) < 0 ||
            *std::max_element(n.begin(), n.end()) > 65535)
          continue;
        const octomap::OcTreeKey neighbour(n[0], n[1], n[2]);
        bool piece = false;
        if (!seen.insert(neighbour).second)
          continue;
        if (!mayGrowInto(own, other, neighbour, rule, owners, self, &piece))
        {
          if (piece)
            touched->insert(neighbour);
          continue;
        }
        next.push_back(neighbour);
        for (int i = 0; i < 3; ++i)
        {
          lo_key[i] = std::min(lo_key[i], n[i]);
          hi_key[i] = std::max(hi_key[i], n[i]);
        }
      }
    frontier.swap(next);
  }
  if (hi_key[0] < 0)
    return;
  for (int i = 0; i < 3; ++i)
  {
    cluster->min[i] = std::min(cluster->min[i], (lo_key[i] - kLeafKeyOffset) * res);
    cluster->max[i] = std::max(cluster->max[i], (hi_key[i] + 1 - kLeafKeyOffset) * res);
  }
}

}  // namespace spatial_change_detection
