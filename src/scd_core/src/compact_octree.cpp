#include "scd_core/compact_octree.h"

#include <cstring>
#include <limits>
#include <stdexcept>

#include "octree_body.h"

namespace spatial_change_detection
{
namespace
{
constexpr int kTreeDepth = 16;

/// Child i's 2-bit code in a binary record: 00 unknown, 10 (bit 0 set) free leaf, 01 occupied
/// leaf, 11 inner node (liboctomap's readBinaryNode).
unsigned childCode(const unsigned char* record, unsigned i)
{
  return (record[i / 4] >> ((i % 4) * 2)) & 3u;
}
constexpr unsigned kFreeLeaf = 1, kOccupiedLeaf = 2, kInner = 3;

/// Number of nodes in a validated body: the block of each record's children is reserved up front,
/// so the array never grows (a copy on growth would double the peak).
std::size_t countNodes(bool binary, std::size_t node_bytes, const char* data, std::size_t size)
{
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  if (binary)
  {
    std::size_t nodes = 1;
    for (std::size_t i = 0; i + 1 < size; i += 2)
      for (unsigned c = 0; c < 8; ++c)
        nodes += childCode(bytes + i, c) != 0 ? 1 : 0;
    return nodes;
  }
  // Full format: every record is node_bytes of payload and one child byte.
  return size / (node_bytes + 1);
}

/// Builds the array from a validated body, in the stream's order (depth first), each record's
/// children as one consecutive block appended when the record is read.
class BodyParser
{
public:
  BodyParser(const char* data, std::vector<CompactOcTreeNode>* nodes, float clamp_min, float clamp_max,
             std::size_t node_bytes, bool keep_values, float threshold)
    : data_(reinterpret_cast<const unsigned char*>(data)), nodes_(*nodes), clamp_min_(clamp_min),
      clamp_max_(clamp_max), node_bytes_(node_bytes), keep_values_(keep_values), threshold_(threshold)
  {
  }

  /// liboctomap's readBinaryNode: leaves at the clamping bounds, inner nodes the max of their
  /// children, the root (which the format gives no value) the upper bound.
  void binaryNode(std::size_t index)
  {
    const unsigned char* record = data_ + pos_;
    pos_ += 2;
    std::uint8_t mask = 0;
    for (unsigned c = 0; c < 8; ++c)
      mask |= childCode(record, c) != 0 ? (1u << c) : 0u;
    const std::size_t first = append(index, mask);
    std::size_t slot = first;
    for (unsigned c = 0; c < 8; ++c)
    {
      const unsigned code = childCode(record, c);
      if (code == 0)
        continue;
      nodes_[slot].log_odds = code == kFreeLeaf ? clamp_min_ : clamp_max_;
      ++slot;
    }
    slot = first;
    for (unsigned c = 0; c < 8; ++c)
    {
      const unsigned code = childCode(record, c);
      if (code == 0)
        continue;
      if (code == kInner)
      {
        binaryNode(slot);
        nodes_[slot].log_odds = maxChild(slot);
      }
      ++slot;
    }
  }

  /// liboctomap's readNodesRecurs: the value, then the child byte, then the children in order.
  /// Other classes than OcTree (keep_values false) go through the binary format in toOcTree(),
  /// which keeps only each leaf's state: the same is done here.
  void fullNode(std::size_t index)
  {
    float value;
    std::memcpy(&value, data_ + pos_, sizeof(value));
    pos_ += node_bytes_;
    const std::uint8_t mask = data_[pos_++];
    nodes_[index].log_odds = value;
    const std::size_t first = append(index, mask);
    std::size_t slot = first;
    for (unsigned c = 0; c < 8; ++c)
      if ((mask >> c) & 1u)
        fullNode(slot++);
    if (keep_values_)
      return;
    if (mask == 0)
      nodes_[index].log_odds = value >= threshold_ ? clamp_max_ : clamp_min_;
    else
      nodes_[index].log_odds = maxChild(index);
  }

private:
  std::size_t append(std::size_t index, std::uint8_t mask)
  {
    const std::size_t first = nodes_.size();
    nodes_[index].children = mask;
    nodes_[index].first_child = static_cast<std::uint32_t>(first);
    nodes_.resize(first + static_cast<std::size_t>(__builtin_popcount(mask)));
    return first;
  }

  float maxChild(std::size_t index) const
  {
    // OcTreeNode::getMaxChildLogOdds: -FLT_MAX for a record without children.
    float best = -std::numeric_limits<float>::max();
    const CompactOcTreeNode& node = nodes_[index];
    for (int i = 0; i < __builtin_popcount(node.children); ++i)
    {
      const float value = nodes_[node.first_child + i].log_odds;  // a copy: the member is unaligned
      if (value > best)
        best = value;
    }
    return best;
  }

  const unsigned char* data_;
  std::size_t pos_ = 0;
  std::vector<CompactOcTreeNode>& nodes_;
  const float clamp_min_, clamp_max_;
  const std::size_t node_bytes_;
  const bool keep_values_;
  const float threshold_;
};
}  // namespace

CompactOcTree::CompactOcTree(double resolution)
{
  resetGrid(resolution);
}

CompactOcTree::CompactOcTree(const octomap::OcTree& tree)
{
  resetGrid(tree.getResolution());
  occupancy_threshold_log_ = tree.getOccupancyThresLog();
  if (!tree.getRoot())
    return;
  if (tree.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("CompactOcTree: more than 2^32 nodes");
  nodes_.reserve(tree.size());
  nodes_.push_back({ tree.getRoot()->getLogOdds(), 0, 0 });
  copyFrom(tree, tree.getRoot(), 0);
}

void CompactOcTree::resetGrid(double resolution)
{
  grid_ = std::make_unique<octomap::OcTree>(resolution);
  occupancy_threshold_log_ = grid_->getOccupancyThresLog();
  nodes_.clear();
}

void CompactOcTree::copyFrom(const octomap::OcTree& tree, const octomap::OcTreeNode* node, std::size_t index)
{
  std::uint8_t mask = 0;
  if (tree.nodeHasChildren(node))
    for (unsigned c = 0; c < 8; ++c)
      mask |= tree.nodeChildExists(node, c) ? (1u << c) : 0u;
  const std::size_t first = nodes_.size();
  nodes_[index].children = mask;
  nodes_[index].first_child = static_cast<std::uint32_t>(first);
  for (unsigned c = 0; c < 8; ++c)
    if ((mask >> c) & 1u)
      nodes_.push_back({ tree.getNodeChild(node, c)->getLogOdds(), 0, 0 });
  std::size_t slot = first;
  for (unsigned c = 0; c < 8; ++c)
    if ((mask >> c) & 1u)
      copyFrom(tree, tree.getNodeChild(node, c), slot++);
}

const CompactOcTreeNode* CompactOcTree::search(const octomap::OcTreeKey& key) const
{
  // OcTreeBaseImpl::search at full depth: the finest existing node on the key's path, or null if
  // the path leaves the tree at an inner node.
  const NodeType* node = getRoot();
  if (!node)
    return nullptr;
  for (int i = kTreeDepth - 1; i >= 0; --i)
  {
    const unsigned pos = octomap::computeChildIdx(key, i);
    if (nodeChildExists(node, pos))
      node = getNodeChild(node, pos);
    else
      return nodeHasChildren(node) ? nullptr : node;
  }
  return node;
}

const CompactOcTreeNode* CompactOcTree::search(double x, double y, double z) const
{
  octomap::OcTreeKey key;
  if (!grid_->coordToKeyChecked(x, y, z, key))
    return nullptr;
  return search(key);
}

bool CompactOcTree::readBody(const std::string& id, double resolution, bool binary, const char* data,
                             std::size_t size, std::string* error)
{
  nodes_.clear();
  nodes_.shrink_to_fit();
  if (!checkTreeBody(id, resolution, binary, data, size, error))
    return false;
  resetGrid(resolution);
  if (binary && isBareRootBinary(data, size))
    return true;
  const std::size_t node_bytes = binary ? 0 : (id == "ColorOcTree" ? sizeof(float) + 3 : sizeof(float));
  const std::size_t count = countNodes(binary, node_bytes, data, size);
  if (count > std::numeric_limits<std::uint32_t>::max())
  {
    if (error)
      *error = "tree of " + std::to_string(count) + " nodes: more than a compact tree holds (2^32)";
    return false;
  }
  nodes_.reserve(count);
  nodes_.push_back({ static_cast<float>(grid_->getClampingThresMaxLog()), 0, 0 });
  BodyParser parser(data, &nodes_, static_cast<float>(grid_->getClampingThresMinLog()),
                    static_cast<float>(grid_->getClampingThresMaxLog()), node_bytes, id == "OcTree",
                    occupancy_threshold_log_);
  if (binary)
    parser.binaryNode(0);
  else
    parser.fullNode(0);
  if (!binary && id != "OcTree" && nodes_[0].children == 0)
    nodes_.clear();  // a lone root leaf converts to a bare root: nothing known (toOcTree)
  else if (!binary && id != "OcTree")
    nodes_[0].log_odds = static_cast<float>(grid_->getClampingThresMaxLog());
  return true;
}

std::unique_ptr<CompactOcTree> readCompactOcTreeFile(const std::string& path, std::string* error)
{
  OctreeFileBody body;
  if (!readOctreeFileBody(path, &body, error))
    return nullptr;
  auto tree = std::make_unique<CompactOcTree>();
  std::string reason;
  if (!tree->readBody(body.id, body.resolution, body.binary, body.data.data(), body.data.size(), &reason))
  {
    if (error)
      *error = path + ": " + reason;
    return nullptr;
  }
  return tree;
}

}  // namespace spatial_change_detection
