/**
 * @file morton_update.h
 * @brief Applies many single-voxel log-odds updates to an OcTree in one Morton-ordered descent
 *        (private to scd_builder).
 */
#ifndef SCD_CORE_BUILDER_MORTON_UPDATE_H
#define SCD_CORE_BUILDER_MORTON_UPDATE_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/builder/fast_integrator.h"

namespace spatial_change_detection
{
namespace builder
{
/** Bit b of a byte moved to bit 3*b (Morton spreading, one byte at a time). */
extern const std::array<std::uint32_t, 256> kMortonSpread;

/**
 * An update code: the key's Morton code (bit 3*l + a = bit l of key axis a, a = x,y,z, the order of
 * OctoMap's child index) shifted left by one, plus 1 for a hit, 0 for a miss. Inline: it runs
 * once per updated voxel.
 */
inline std::uint64_t updateCode(const octomap::OcTreeKey& key, bool occupied)
{
  std::uint64_t morton = 0;
  for (unsigned a = 0; a < 3; ++a)
    morton |= (std::uint64_t(kMortonSpread[key[a] & 0xff]) | (std::uint64_t(kMortonSpread[key[a] >> 8]) << 24)) << a;
  return (morton << 1) | (occupied ? 1u : 0u);
}

/** Inverse of updateCode's key part. */
octomap::OcTreeKey keyOfCode(std::uint64_t code);

/** Sorts codes ascending (splits on high differing bits, then LSD radix sort on the rest). */
void sortCodes(std::vector<std::uint64_t>* codes, std::vector<std::uint64_t>* scratch);
/** The same with the caller's histogram buffer (a short-lived thread's own would be new each time). */
void sortCodes(std::vector<std::uint64_t>* codes, std::vector<std::uint64_t>* scratch, std::vector<std::size_t>* count);

/**
 * Applies each update (at most one per key) as OcTree::updateNode(key, hit/miss, lazy_eval=false)
 * would, in one descent: each inner node is visited, expanded, pruned and re-evaluated once per
 * batch instead of once per key. Leaves (and pruned inner nodes) already clamped in the update's
 * direction are skipped, as in updateNode's early abort, and a subtree in which every update was
 * skipped is not re-evaluated or pruned either (the sequential calls would not touch it). The
 * resulting tree equals the sequential one.
 * @param codes    sorted ascending, unique keys
 * @param changes  if not null, receives every voxel that was unknown before or whose
 *                 occupied/free classification flipped (appended, in code order)
 */
void applySortedUpdates(octomap::OcTree& tree, const std::vector<std::uint64_t>& codes,
                        std::vector<CellChange>* changes = nullptr);

/**
 * If the tree has no root yet, applies code *b through OcTree::updateNode (the only public way to
 * make the root) and reports it in *changes as applySortedUpdates would. @return the codes left: b + 1
 * if it did, else b.
 */
const std::uint64_t* ensureRoot(octomap::OcTree& tree, const std::uint64_t* b, std::vector<CellChange>* changes);

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_MORTON_UPDATE_H
