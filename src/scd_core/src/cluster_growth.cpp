#include "cluster_growth.h"

#include <utility>

#include "clusters.h"
#include "leaf_key_set.h"

namespace spatial_change_detection
{
namespace
{
using Key = octomap::OcTreeKey;

/// Calls visit(neighbour) for the 26 neighbours of k inside the key range.
template <class Visit>
void forNeighbours(const Key& k, Visit visit)
{
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int x = k[0] + dx, y = k[1] + dy, z = k[2] + dz;
        if ((dx == 0 && dy == 0 && dz == 0) || x < 0 || y < 0 || z < 0 || x > 0xFFFF || y > 0xFFFF || z > 0xFFFF)
          continue;
        visit(Key(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y),
                  static_cast<octomap::key_type>(z)));
      }
}

/// The leaf at k if `own` shows occupied evidence there and `other` no evidence either way.
template <class Tree>
bool unseenSurface(const Tree& own, const Tree& other, const EvidenceRule& rule, const BoundingBox* clip,
                   const Key& k, Cell* leaf)
{
  const auto* node = own.search(k);
  if (!node || rule.classify(own.isNodeOccupied(node), node->getLogOdds()) != Evidence::Occupied)
    return false;
  const auto* seen = other.search(k);
  if (seen && rule.classify(other.isNodeOccupied(seen), seen->getLogOdds()) != Evidence::None)
    return false;
  leaf->index = { { k[0], k[1], k[2] } };
  leaf->depth = kMaxDepth;
  leaf->occupied = true;
  leaf->log_odds = node->getLogOdds();
  return !clip || clip->containsPoint(leaf->box(own.getResolution()).center());
}

template <class Tree>
void growIn(std::vector<Cluster>* clusters, std::size_t first, const Tree& own, const Tree& other,
            const EvidenceRule& rule, int max_voxels, const BoundingBox* clip)
{
  const std::size_t n = clusters->size() > first ? clusters->size() - first : 0;
  if (n == 0 || max_voxels <= 0)
    return;
  // Every leaf looked at: the clusters' own, the grown ones, and those unseenSurface refused
  // (its answer does not depend on the cluster asking, so no leaf is looked up twice).
  LeafKeySet looked;
  std::vector<std::vector<Key>> frontier(n);
  for (std::size_t i = 0; i < n; ++i)
    frontier[i] = leafKeys((*clusters)[first + i].cells, &looked);
  std::vector<std::vector<Cell>> grown(n);
  for (int step = 0; step < max_voxels; ++step)
    for (std::size_t i = 0; i < n; ++i)
    {
      std::vector<Key> next;
      for (const Key& k : frontier[i])
        forNeighbours(k, [&](const Key& nk) {
          Cell leaf;
          if (looked.insert(nk) && unseenSurface(own, other, rule, clip, nk, &leaf))
          {
            grown[i].push_back(leaf);
            next.push_back(nk);
          }
        });
      frontier[i] = std::move(next);
    }
  const double resolution = own.getResolution();
  for (std::size_t i = 0; i < n; ++i)
  {
    if (grown[i].empty())
      continue;
    Cluster& cluster = (*clusters)[first + i];
    std::vector<Cell> cells = std::move(cluster.cells);
    cells.insert(cells.end(), grown[i].begin(), grown[i].end());
    cluster = makeCluster(cluster.kind, std::move(cells), resolution);
  }
}

}  // namespace

void growIntoUnseen(std::vector<Cluster>* clusters, std::size_t first, const octomap::OcTree& own,
                    const octomap::OcTree& other, const EvidenceRule& rule, int max_voxels, const BoundingBox* clip)
{
  growIn(clusters, first, own, other, rule, max_voxels, clip);
}

void growIntoUnseen(std::vector<Cluster>* clusters, std::size_t first, const CompactOcTree& own,
                    const CompactOcTree& other, const EvidenceRule& rule, int max_voxels, const BoundingBox* clip)
{
  growIn(clusters, first, own, other, rule, max_voxels, clip);
}

}  // namespace spatial_change_detection
