#pragma once

// The extent of a cluster's object beyond its inconsistent cells (DetectionConfig::
// extent_growth_max_m), for either tree type (octomap::OcTree and CompactOcTree), so the full and
// the incremental comparisons report the same bounds.

#include <algorithm>
#include <array>
#include <cmath>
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

/// What the growth may pass: own evidence of occupied space, and in the other tree no occupied
/// leaf and no free evidence, unless the tolerance ring (ring voxels, L-inf) vetoed that evidence.
struct GrowthRule
{
  float own_min_log_odds;         ///< own leaf log-odds >= this
  float other_free_max_log_odds;  ///< other leaf log-odds <= this: free evidence
  int ring_voxels;                ///< the tolerance ring in voxels (0: no ring)
  int max_steps;                  ///< voxels past the cells, at most
};

/// True if `other` classifies a leaf within `ring` voxels (L-inf) of key occupied.
template <class Tree>
bool occupiedWithin(const Tree& other, const std::array<int, 3>& key, int ring)
{
  for (int i = -ring; i <= ring; ++i)
    for (int j = -ring; j <= ring; ++j)
      for (int k = -ring; k <= ring; ++k)
      {
        const int x = key[0] + i, y = key[1] + j, z = key[2] + k;
        if (std::min({ x, y, z }) < 0 || std::max({ x, y, z }) > 65535)
          continue;
        const auto* leaf = other.search(octomap::OcTreeKey(x, y, z));
        if (leaf && other.isNodeOccupied(leaf))
          return true;
      }
  return false;
}

/// True if the growth may take the leaf voxel at key n.
template <class Tree>
bool mayGrowInto(const Tree& own, const Tree& other, const std::array<int, 3>& n, const GrowthRule& rule,
                 bool* change)
{
  *change = false;
  const octomap::OcTreeKey key(n[0], n[1], n[2]);
  const auto* mine = own.search(key);
  if (!mine || !own.isNodeOccupied(mine) || mine->getLogOdds() < rule.own_min_log_odds)
    return false;
  const auto* theirs = other.search(key);
  if (!theirs)
    return true;  // out of the other recording's sight
  if (other.isNodeOccupied(theirs))
    return false;
  // Free evidence there is a change (another cluster's cell, or one the filters dropped) unless
  // the ring vetoed it: the band beside an unchanged surface.
  if (theirs->getLogOdds() > rule.other_free_max_log_odds || occupiedWithin(other, n, rule.ring_voxels))
    return true;
  *change = true;
  return false;
}

/**
 * Widens cluster->min/max over the leaf voxels reachable from its cells (26-neighbours, at most
 * rule.max_steps voxels away, and at most the cells' largest side) that mayGrowInto() allows:
 * the rest of the object's seen surface that the comparison could not call inconsistent (surface
 * the other recording never observed, or the band the tolerance ring vetoed beside an unchanged
 * surface). Only within the
 * cells' height: the front face a camera sees spans the object's height (the support rule of
 * setExtentCenter then takes the bottom down), while a fixture shifted by the calibration error
 * (a rack post, occupied in one tree, free in the other beside it) would lead the growth up or
 * down along it. Cells, volume and centre unchanged.
 */
template <class Tree>
void growExtent(Cluster* cluster, const Tree& own, const Tree& other, const GrowthRule& rule, KeySet* touched)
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
        bool change = false;
        if (!seen.insert(neighbour).second)
          continue;
        if (!mayGrowInto(own, other, n, rule, &change))
        {
          if (change)
            touched->insert(neighbour);  // another change's voxel: maybe a piece of this object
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
