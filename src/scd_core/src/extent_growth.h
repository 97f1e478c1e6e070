#pragma once

// The extent of a cluster's object beyond its inconsistent cells (DetectionConfig::
// extent_growth_max_m), for either tree type (octomap::OcTree and CompactOcTree), so the full and
// the incremental comparisons report the same bounds.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_set>
#include <utility>
#include <vector>

#include <octomap/OcTreeKey.h>

#include "scd_core/cell.h"
#include "scd_core/types.h"
#include "leaf_key_set.h"
#include "search_cursor.h"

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

/// What the growth may pass: own evidence of occupied space that the other tree does not hold
/// occupied and that is no cell of another cluster of the kind.
struct GrowthRule
{
  float own_min_log_odds;  ///< own leaf log-odds >= this
  int max_steps;           ///< voxels past the cells, at most
};

/// Leaf key -> index (from `begin`) of the cluster in [begin, end) whose cells hold it: sorted
/// packed keys, built once per kind and looked up only for voxels the growth's own tree holds
/// occupied (a hash map's node per cell cost as much as the walks).
class KeyOwners
{
public:
  void add(const octomap::OcTreeKey& key, std::size_t owner) { entries_.emplace_back(packKey(key), owner); }
  void seal() { std::sort(entries_.begin(), entries_.end()); }

  /// The owner of the key, or null if no cell holds it.
  const std::size_t* find(const octomap::OcTreeKey& key) const
  {
    const std::uint64_t packed = packKey(key);
    const auto it = std::lower_bound(entries_.begin(), entries_.end(), std::make_pair(packed, std::size_t{ 0 }));
    return it != entries_.end() && it->first == packed ? &it->second : nullptr;
  }

private:
  std::vector<std::pair<std::uint64_t, std::size_t>> entries_;
};

inline KeyOwners cellOwners(const std::vector<Cluster>& clusters, std::size_t begin, std::size_t end)
{
  KeyOwners owners;
  for (std::size_t i = begin; i < end; ++i)
  {
    LeafKeySet keys;
    for (const octomap::OcTreeKey& key : leafKeys(clusters[i].cells, &keys))
      owners.add(key, i - begin);
  }
  owners.seal();
  return owners;
}

/// True if the growth of cluster `self` may take the leaf voxel at key n; *piece if n is a cell
/// of another cluster of the kind (the growth stops there: a piece of the same object, maybe).
/// What passes besides unseen space: the band the tolerance ring vetoed beside an unchanged
/// surface, and inconsistent cells the filters dropped (specks, outside the searchable box).
/// Own occupancy is tested first: most neighbours fail it, and every cell of a cluster passes it.
template <class Tree>
bool mayGrowInto(SearchCursor<Tree>* own, SearchCursor<Tree>* other, const Tree& own_tree, const Tree& other_tree,
                 const octomap::OcTreeKey& key, const GrowthRule& rule, const KeyOwners& owners, std::size_t self,
                 bool* piece)
{
  *piece = false;
  const auto* mine = own->search(key);
  if (!mine || !own_tree.isNodeOccupied(mine) || mine->getLogOdds() < rule.own_min_log_odds)
    return false;
  const std::size_t* owner = owners.find(key);
  *piece = owner && *owner != self;
  if (*piece)
    return false;
  const auto* theirs = other->search(key);
  return !theirs || !other_tree.isNodeOccupied(theirs);
}

/// growExtent's walk, with `seen` the set of the voxels looked at (a LeafKeyGrid or a LeafKeySet).
template <class Tree, class Seen>
void growWalk(Cluster* cluster, const Tree& own, const Tree& other, const GrowthRule& rule, const KeyOwners& owners,
              std::size_t self, int max_steps, int bottom, int top, Seen* seen, KeySet* touched)
{
  const double res = own.getResolution();
  SearchCursor<Tree> own_cursor(own), other_cursor(other);
  std::vector<octomap::OcTreeKey> frontier = leafKeys(cluster->cells, seen);
  std::array<int, 3> lo_key{ { 65535, 65535, 65535 } }, hi_key{ { -1, -1, -1 } };
  for (int step = 0; step < max_steps && !frontier.empty(); ++step)
  {
    std::vector<octomap::OcTreeKey> next;
    for (const octomap::OcTreeKey& key : frontier)
    {
      // The 26 neighbours inside the key range and within the cells' height.
      const int z_lo = std::max(-1, bottom - key[2]), z_hi = std::min(1, top - key[2]);
      const int y_lo = key[1] > 0 ? -1 : 0, y_hi = key[1] < 65535 ? 1 : 0;
      const int x_lo = key[0] > 0 ? -1 : 0, x_hi = key[0] < 65535 ? 1 : 0;
      for (int dz = z_lo; dz <= z_hi; ++dz)
        for (int dy = y_lo; dy <= y_hi; ++dy)
          for (int dx = x_lo; dx <= x_hi; ++dx)
          {
            if (dx == 0 && dy == 0 && dz == 0)
              continue;
            const octomap::OcTreeKey neighbour(key[0] + dx, key[1] + dy, key[2] + dz);
            if (!seen->insert(neighbour))
              continue;
            bool piece = false;
            if (!mayGrowInto(&own_cursor, &other_cursor, own, other, neighbour, rule, owners, self, &piece))
            {
              if (piece)
                touched->insert(neighbour);
              continue;
            }
            next.push_back(neighbour);
            for (int i = 0; i < 3; ++i)
            {
              lo_key[i] = std::min<int>(lo_key[i], neighbour[i]);
              hi_key[i] = std::max<int>(hi_key[i], neighbour[i]);
            }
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
  const int bottom = static_cast<int>(std::lround(cluster->min[2] / res)) + kLeafKeyOffset;
  const int top = static_cast<int>(std::lround(cluster->max[2] / res)) + kLeafKeyOffset - 1;
  // The walk stays within max_steps of the cells, and within their height.
  std::array<int, 3> lo{ { 0, 0, bottom } }, hi{ { 0, 0, top } };
  for (int i = 0; i < 2; ++i)
  {
    lo[i] = std::max(0, static_cast<int>(std::lround(cluster->min[i] / res)) + kLeafKeyOffset - max_steps);
    hi[i] = std::min(65535, static_cast<int>(std::lround(cluster->max[i] / res)) + kLeafKeyOffset - 1 + max_steps);
  }
  if (LeafKeyGrid::fits(lo, hi))
  {
    LeafKeyGrid seen(lo, hi);
    growWalk(cluster, own, other, rule, owners, self, max_steps, bottom, top, &seen, touched);
  }
  else
  {
    LeafKeySet seen;
    growWalk(cluster, own, other, rule, owners, self, max_steps, bottom, top, &seen, touched);
  }
}

}  // namespace spatial_change_detection
