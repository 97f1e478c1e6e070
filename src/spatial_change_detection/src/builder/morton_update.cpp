#include "morton_update.h"

#include <array>

namespace spatial_change_detection
{
namespace builder
{
namespace
{
// Spreads the 8 bits of a byte to bits 0, 3, 6, ... 21.
std::array<std::uint32_t, 256> makeSpreadTable()
{
  std::array<std::uint32_t, 256> t{};
  for (unsigned v = 0; v < 256; ++v)
    for (unsigned b = 0; b < 8; ++b)
      if (v & (1u << b))
        t[v] |= 1u << (3 * b);
  return t;
}
const std::array<std::uint32_t, 256> kSpread = makeSpreadTable();

std::uint64_t spread16(std::uint16_t v)
{
  return std::uint64_t(kSpread[v & 0xff]) | (std::uint64_t(kSpread[v >> 8]) << 24);
}

constexpr unsigned kTreeDepth = 16;

class BatchDescent
{
public:
  explicit BatchDescent(octomap::OcTree& tree)
    : tree_(tree)
    , hit_(tree.getProbHitLog())
    , miss_(tree.getProbMissLog())
    , clamp_min_(tree.getClampingThresMinLog())
    , clamp_max_(tree.getClampingThresMaxLog())
  {
  }

  void run(octomap::OcTreeNode* node, unsigned depth, bool created, const std::uint64_t* b, const std::uint64_t* e)
  {
    if (depth == kTreeDepth)
    {
      tree_.updateNodeLogOdds(node, (*b & 1) ? hit_ : miss_);
      return;
    }
    if (!tree_.nodeHasChildren(node) && !created && isSaturated(node->getLogOdds(), b, e))
      return;  // a pruned leaf that these updates cannot change (updateNode's early abort)
    const unsigned shift = 3 * (kTreeDepth - 1 - depth) + 1;
    for (const std::uint64_t* p = b; p != e;)
    {
      const unsigned child = unsigned(*p >> shift) & 7u;
      const std::uint64_t* q = p + 1;
      while (q != e && (unsigned(*q >> shift) & 7u) == child)
        ++q;
      bool child_created = false;
      if (!tree_.nodeChildExists(node, child))
      {
        // Same rule as OccupancyOcTreeBase::updateNodeRecurs: a childless old node is a pruned
        // leaf and is expanded; otherwise only the requested child is created.
        if (!tree_.nodeHasChildren(node) && !created)
          tree_.expandNode(node);
        else
        {
          tree_.createNodeChild(node, child);
          child_created = true;
        }
      }
      run(tree_.getNodeChild(node, child), depth + 1, child_created, p, q);
      p = q;
    }
    if (!tree_.pruneNode(node))
      node->updateOccupancyChildren();
  }

private:
  bool isSaturated(float log_odds, const std::uint64_t* b, const std::uint64_t* e) const
  {
    const bool at_max = log_odds >= clamp_max_, at_min = log_odds <= clamp_min_;
    if (!at_max && !at_min)
      return false;
    for (const std::uint64_t* p = b; p != e; ++p)
      if (((*p & 1) != 0) != at_max)
        return false;
    return true;
  }

  octomap::OcTree& tree_;
  const float hit_, miss_, clamp_min_, clamp_max_;
};
}  // namespace

std::uint64_t updateCode(const octomap::OcTreeKey& key, bool occupied)
{
  const std::uint64_t morton = spread16(key[0]) | (spread16(key[1]) << 1) | (spread16(key[2]) << 2);
  return (morton << 1) | (occupied ? 1u : 0u);
}

octomap::OcTreeKey keyOfCode(std::uint64_t code)
{
  const std::uint64_t morton = code >> 1;
  unsigned k[3] = { 0, 0, 0 };
  for (unsigned b = 0; b < kTreeDepth; ++b)
    for (unsigned a = 0; a < 3; ++a)
      k[a] |= unsigned((morton >> (3 * b + a)) & 1u) << b;
  return octomap::OcTreeKey(k[0], k[1], k[2]);
}

void sortCodes(std::vector<std::uint64_t>* codes, std::vector<std::uint64_t>* scratch)
{
  // 4 passes of 13 bits cover the 49 used bits; all histograms come from one read, and passes
  // whose digit is the same for every code (high key bits of a small scan) are skipped.
  constexpr unsigned kBits = 13, kBuckets = 1u << kBits, kPasses = 4;
  std::vector<std::size_t> count(std::size_t(kPasses) * kBuckets, 0);
  for (std::uint64_t c : *codes)
    for (unsigned pass = 0; pass < kPasses; ++pass)
      ++count[pass * kBuckets + ((c >> (pass * kBits)) & (kBuckets - 1))];
  scratch->resize(codes->size());
  std::vector<std::uint64_t>* src = codes;
  std::vector<std::uint64_t>* dst = scratch;
  for (unsigned pass = 0; pass < kPasses; ++pass)
  {
    std::size_t* hist = &count[pass * kBuckets];
    const unsigned shift = pass * kBits;
    if (!src->empty() && hist[((*src)[0] >> shift) & (kBuckets - 1)] == src->size())
      continue;  // one digit value only: this pass would not reorder anything
    std::size_t sum = 0;
    for (unsigned d = 0; d < kBuckets; ++d)
    {
      const std::size_t n = hist[d];
      hist[d] = sum;
      sum += n;
    }
    for (std::uint64_t c : *src)
      (*dst)[hist[(c >> shift) & (kBuckets - 1)]++] = c;
    std::swap(src, dst);
  }
  if (src != codes)  // the result ended in scratch
    codes->swap(*scratch);
}

void applySortedUpdates(octomap::OcTree& tree, const std::vector<std::uint64_t>& codes)
{
  if (codes.empty())
    return;
  const std::uint64_t* b = codes.data();
  const std::uint64_t* e = b + codes.size();
  if (tree.getRoot() == nullptr)
  {
    // The root is protected in liboctomap; the first update through the public API creates it.
    tree.updateNode(keyOfCode(*b), (*b & 1) != 0, false);
    ++b;
    if (b == e)
      return;
  }
  BatchDescent(tree).run(tree.getRoot(), 0, false, b, e);
}

}  // namespace builder
}  // namespace spatial_change_detection
