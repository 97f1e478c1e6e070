/**
 * @file compact_octree.h
 * @brief A read-only octree in one array (9 bytes a node), for comparing maps of warehouse size.
 *        ROS-free.
 *
 * liboctomap's OcTree allocates every node (16 bytes) and every children array (8 pointers) on
 * the heap: 32 + 80 bytes of malloc chunks, about 1.7x its own memoryUsage(). A 1024-rack map at
 * 2 cm (47 M nodes) then takes ~2 GiB per tree. The detector only reads the trees, so here each
 * node is {log-odds, first child index, child mask}, a node's children are consecutive in the
 * array, and the tree reads .bt/.ot bodies straight into it (no liboctomap tree in between).
 *
 * It offers the part of OcTree's interface the detector's walks use, under the same names
 * (getRoot, nodeHasChildren, nodeChildExists, getNodeChild, isNodeOccupied, search,
 * coordToKeyChecked, computeRayKeys, getResolution), so the same templates run on both and give
 * the same cells.
 */
#ifndef SCD_CORE_COMPACT_OCTREE_H
#define SCD_CORE_COMPACT_OCTREE_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

namespace spatial_change_detection
{
#pragma pack(push, 1)
/// One node: 9 bytes, unaligned (x86 and ARMv8 read unaligned words at full speed).
struct CompactOcTreeNode
{
  float log_odds;
  std::uint32_t first_child;  ///< index of the first existing child; the others follow it
  std::uint8_t children;      ///< bit i set: child i exists
  float getLogOdds() const { return log_odds; }
};
#pragma pack(pop)
static_assert(sizeof(CompactOcTreeNode) == 9, "CompactOcTreeNode must stay packed");

/// Set bits of each byte: a table, since the baseline x86-64 target has no popcnt instruction.
struct BitCountTable
{
  std::uint8_t count[256];
  constexpr BitCountTable() : count()
  {
    for (int i = 0; i < 256; ++i)
      count[i] = static_cast<std::uint8_t>((i & 1) + count[i / 2]);
  }
  constexpr std::uint8_t operator[](unsigned byte) const { return count[byte]; }
};
inline constexpr BitCountTable kBitCount{};

class CompactOcTree
{
public:
  using NodeType = CompactOcTreeNode;

  /// An empty tree of this resolution [m].
  explicit CompactOcTree(double resolution = 0.1);
  /// The same nodes, values and occupancy threshold as `tree`.
  explicit CompactOcTree(const octomap::OcTree& tree);

  double getResolution() const { return grid_->getResolution(); }
  /// Number of nodes (inner and leaves), as OcTree::size().
  std::size_t size() const { return nodes_.size(); }
  /// Bytes held by the node array.
  std::size_t memoryUsage() const { return nodes_.capacity() * sizeof(NodeType); }
  /// Occupancy threshold [log-odds]: a node is occupied if its log-odds is >= this.
  float getOccupancyThresLog() const { return occupancy_threshold_log_; }

  const NodeType* getRoot() const { return nodes_.empty() ? nullptr : nodes_.data(); }
  bool nodeHasChildren(const NodeType* node) const { return node->children != 0; }
  bool nodeChildExists(const NodeType* node, unsigned pos) const { return (node->children >> pos) & 1u; }
  /// Requires nodeChildExists(node, pos).
  const NodeType* getNodeChild(const NodeType* node, unsigned pos) const
  {
    return nodes_.data() + node->first_child + kBitCount[node->children & ((1u << pos) - 1u)];
  }
  bool isNodeOccupied(const NodeType* node) const { return node->log_odds >= occupancy_threshold_log_; }

  /// The leaf (or finest node) containing the key, as OcTree::search(key): null in unknown space.
  const NodeType* search(const octomap::OcTreeKey& key) const;
  /// OcTree::search(x, y, z) [m]: null outside the key range or in unknown space.
  const NodeType* search(double x, double y, double z) const;

  bool coordToKeyChecked(const octomap::point3d& coord, octomap::OcTreeKey& key) const
  {
    return grid_->coordToKeyChecked(coord, key);
  }
  bool computeRayKeys(const octomap::point3d& origin, const octomap::point3d& end, octomap::KeyRay& ray) const
  {
    return grid_->computeRayKeys(origin, end, ray);
  }

  /**
   * Fills the tree from a serialised body (no file header) as decodeTree() takes it (same
   * validation, same tree classes); other occupancy classes keep only each leaf's free/occupied
   * state, as toOcTree() does.
   * @return false (and *error) on an unknown id, bad resolution or malformed data; the tree is
   *         then empty.
   */
  bool readBody(const std::string& id, double resolution, bool binary, const char* data, std::size_t size,
                std::string* error);

private:
  void resetGrid(double resolution);
  void copyFrom(const octomap::OcTree& tree, const octomap::OcTreeNode* node, std::size_t index);

  std::vector<NodeType> nodes_;
  float occupancy_threshold_log_ = 0.0f;
  /// An empty liboctomap tree of the same resolution: the key <-> metre conversions and ray keys,
  /// so they round exactly as the OcTree's do.
  std::unique_ptr<octomap::OcTree> grid_;
};

/**
 * Reads a ".bt" or ".ot" file (as readOcTreeFile: any registered occupancy tree class, chosen by
 * the header, validated) straight into a compact tree.
 * @return nullptr (and *error) if the file cannot be opened, has a bad header or body.
 */
std::unique_ptr<CompactOcTree> readCompactOcTreeFile(const std::string& path, std::string* error);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_COMPACT_OCTREE_H
