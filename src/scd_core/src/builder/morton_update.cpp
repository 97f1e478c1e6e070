#include "morton_update.h"

#include <algorithm>
#include <array>

namespace spatial_change_detection
{
namespace builder
{
namespace
{
// Spreads the 8 bits of a byte to bits 0, 3, 6, ... 21.
constexpr std::array<std::uint32_t, 256> makeSpreadTable()
{
  std::array<std::uint32_t, 256> t{};
  for (unsigned v = 0; v < 256; ++v)
    for (unsigned b = 0; b < 8; ++b)
      if (v & (1u << b))
        t[v] |= 1u << (3 * b);
  return t;
}

constexpr unsigned kTreeDepth = 16;
}  // namespace

// Constant-initialised (no static initialisation order to worry about).
constexpr std::array<std::uint32_t, 256> kMortonSpread = makeSpreadTable();

namespace
{
class BatchDescent
{
public:
  BatchDescent(octomap::OcTree& tree, std::vector<CellChange>* changes)
    : tree_(tree)
    , changes_(changes)
    , hit_(tree.getProbHitLog())
    , miss_(tree.getProbMissLog())
    , clamp_min_(tree.getClampingThresMinLog())
    , clamp_max_(tree.getClampingThresMaxLog())
    , occupied_(tree.getOccupancyThresLog())
  {
  }

  /** @return true if the subtree changed (false: every update was a no-op at a clamping bound). */
  bool run(octomap::OcTreeNode* node, unsigned depth, bool created, const std::uint64_t* b, const std::uint64_t* e)
  {
    if (depth == kTreeDepth)
    {
      const bool hit = (*b & 1) != 0;
      if (!created && isSaturated(node->getLogOdds(), b, e))
        return false;  // updateNode's early abort: a leaf at the bound in the update's direction
      const bool was_occupied = node->getLogOdds() >= occupied_;
      tree_.updateNodeLogOdds(node, hit ? hit_ : miss_);
      if (changes_)
      {
        const bool is_occupied = node->getLogOdds() >= occupied_;
        if (created || was_occupied != is_occupied)
          changes_->push_back({ keyOfCode(*b), is_occupied });
      }
      return true;
    }
    if (!tree_.nodeHasChildren(node) && !created && isSaturated(node->getLogOdds(), b, e))
      return false;  // a pruned leaf that these updates cannot change (updateNode's early abort)
    const unsigned shift = 3 * (kTreeDepth - 1 - depth) + 1;
    bool changed = false;
    for (const std::uint64_t* p = b; p != e;)
    {
      const unsigned child = unsigned(*p >> shift) & 7u;
      const auto in_child = [shift, child](std::uint64_t c) { return (unsigned(c >> shift) & 7u) == child; };
      // Near the root a node holds most of the scan's codes: finding where a child's codes end by
      // bisection instead of a scan saves a pass over all codes per tree level.
      const std::uint64_t* q = p + 1;
      if (e - p > 32)
        q = std::partition_point(q, e, in_child);
      else
        while (q != e && in_child(*q))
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
        changed = true;
      }
      changed |= run(tree_.getNodeChild(node, child), depth + 1, child_created, p, q);
      p = q;
    }
    // Sequential updateNode calls that all abort early never re-evaluate the ancestors either.
    if (changed && !tree_.pruneNode(node))
      node->updateOccupancyChildren();
    return changed;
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
  std::vector<CellChange>* changes_;
  const float hit_, miss_, clamp_min_, clamp_max_, occupied_;
};
}  // namespace

octomap::OcTreeKey keyOfCode(std::uint64_t code)
{
  const std::uint64_t morton = code >> 1;
  unsigned k[3] = { 0, 0, 0 };
  for (unsigned b = 0; b < kTreeDepth; ++b)
    for (unsigned a = 0; a < 3; ++a)
      k[a] |= unsigned((morton >> (3 * b + a)) & 1u) << b;
  return octomap::OcTreeKey(k[0], k[1], k[2]);
}

namespace
{
constexpr unsigned kDigitBits = 13, kBuckets = 1u << kDigitBits;

/** LSD radix sort of [b, e) on the digits that overlap varying (bits that differ between codes). */
void radixSort(std::uint64_t* b, std::uint64_t* e, std::uint64_t varying, std::vector<std::uint64_t>* scratch,
               std::vector<std::size_t>* count)
{
  const std::size_t n = std::size_t(e - b);
  unsigned passes[5], num_passes = 0;
  for (unsigned pass = 0; pass * kDigitBits < 64; ++pass)
    if ((varying >> (pass * kDigitBits)) & (kBuckets - 1))
      passes[num_passes++] = pass;
  if (num_passes == 0)
    return;
  count->assign(std::size_t(num_passes) * kBuckets, 0);
  std::size_t* hist = count->data();
  for (const std::uint64_t* p = b; p != e; ++p)
    for (unsigned j = 0; j < num_passes; ++j)
      ++hist[j * kBuckets + ((*p >> (passes[j] * kDigitBits)) & (kBuckets - 1))];
  if (scratch->size() < n)
    scratch->resize(n);
  std::uint64_t* src = b;
  std::uint64_t* dst = scratch->data();
  for (unsigned j = 0; j < num_passes; ++j)
  {
    std::size_t* h = hist + j * kBuckets;
    std::size_t sum = 0;
    for (unsigned d = 0; d < kBuckets; ++d)
    {
      const std::size_t c = h[d];
      h[d] = sum;
      sum += c;
    }
    const unsigned shift = passes[j] * kDigitBits;
    for (const std::uint64_t* p = src; p != src + n; ++p)
      dst[h[(*p >> shift) & (kBuckets - 1)]++] = *p;
    std::swap(src, dst);
  }
  if (src != b)  // the result ended in scratch
    std::copy(src, src + n, b);
}

/**
 * Sorts [b, e): while the codes differ in bits above two radix digits, splits them on their
 * highest differing bit first (one in-place pass). A scan's keys span a few hundred voxels per
 * axis, but straddling a key-space half (x, y or z crossing 0 m) makes every Morton bit above
 * them differ too; after the split each half needs two radix passes instead of four.
 */
void splitSort(std::uint64_t* b, std::uint64_t* e, unsigned splits_left, std::vector<std::uint64_t>* scratch,
               std::vector<std::size_t>* count)
{
  if (e - b < 2)
    return;
  std::uint64_t varying = 0;
  for (const std::uint64_t* p = b + 1; p != e; ++p)
    varying |= *p ^ *b;
  if (splits_left == 0 || (varying >> (2 * kDigitBits)) == 0)
  {
    radixSort(b, e, varying, scratch, count);
    return;
  }
  const std::uint64_t bit = std::uint64_t(1) << (63 - __builtin_clzll(varying));
  std::uint64_t* mid = std::partition(b, e, [bit](std::uint64_t c) { return (c & bit) == 0; });
  splitSort(b, mid, splits_left - 1, scratch, count);
  splitSort(mid, e, splits_left - 1, scratch, count);
}
}  // namespace

void sortCodes(std::vector<std::uint64_t>* codes, std::vector<std::uint64_t>* scratch)
{
  thread_local std::vector<std::size_t> count;  // histograms, kept to avoid a 200 kB allocation per call
  sortCodes(codes, scratch, &count);
}

void sortCodes(std::vector<std::uint64_t>* codes, std::vector<std::uint64_t>* scratch, std::vector<std::size_t>* count)
{
  splitSort(codes->data(), codes->data() + codes->size(), 3, scratch, count);
}

void applySortedUpdates(octomap::OcTree& tree, const std::vector<std::uint64_t>& codes,
                        std::vector<CellChange>* changes)
{
  if (codes.empty())
    return;
  const std::uint64_t* b = codes.data();
  const std::uint64_t* e = b + codes.size();
  if (tree.getRoot() == nullptr)
  {
    // The root is protected in liboctomap; the first update through the public API creates it.
    const octomap::OcTreeNode* first = tree.updateNode(keyOfCode(*b), (*b & 1) != 0, false);
    if (changes)
      changes->push_back({ keyOfCode(*b), tree.isNodeOccupied(first) });
    ++b;
    if (b == e)
      return;
  }
  BatchDescent(tree, changes).run(tree.getRoot(), 0, false, b, e);
}

}  // namespace builder
}  // namespace spatial_change_detection
