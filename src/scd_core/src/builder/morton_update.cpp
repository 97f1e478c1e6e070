#include "morton_update.h"

#include <algorithm>
#include <array>

#include "batch_descent.h"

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

using descent_detail::kTreeDepth;
}  // namespace

// Constant-initialised (no static initialisation order to worry about).
constexpr std::array<std::uint32_t, 256> kMortonSpread = makeSpreadTable();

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

const std::uint64_t* ensureRoot(octomap::OcTree& tree, const std::uint64_t* b, std::vector<CellChange>* changes)
{
  if (tree.getRoot() != nullptr)
    return b;
  // The root is protected in liboctomap; the first update through the public API creates it.
  const octomap::OcTreeNode* first = tree.updateNode(keyOfCode(*b), (*b & 1) != 0, false);
  if (changes)
    changes->push_back({ keyOfCode(*b), tree.isNodeOccupied(first) });
  return b + 1;
}

void applySortedUpdates(octomap::OcTree& tree, const std::vector<std::uint64_t>& codes,
                        std::vector<CellChange>* changes)
{
  if (codes.empty())
    return;
  const std::uint64_t* e = codes.data() + codes.size();
  const std::uint64_t* b = ensureRoot(tree, codes.data(), changes);
  if (b != e)
    BatchDescent(tree, tree, changes).run(tree.getRoot(), 0, false, b, e);
}

}  // namespace builder
}  // namespace spatial_change_detection
