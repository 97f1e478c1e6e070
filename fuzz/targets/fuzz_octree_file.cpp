// readOcTreeFile on an OctoMap file whose first line is fixed (the .bt one if FUZZ_BINARY_FILE is 1,
// else the .ot one), so each build of this file stays in its format and mutates the rest of the header and body.
// An accepted tree must also survive what the detector does next: walk its leaves, and a binary
// round trip through decodeTree that gives back the same leaves (a validator that lets a broken
// tree through would show here). readCompactOcTreeFile must accept and refuse the same files and
// hold the same nodes as the accepted OcTree (the detector's compact path reads files itself).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "scd_core/compact_octree.h"
#include "scd_core/octree_io.h"
#include "temp_file.h"

#if FUZZ_BINARY_FILE
#define FUZZ_FIRST_LINE "# Octomap OcTree binary file\n"
#else
#define FUZZ_FIRST_LINE "# Octomap OcTree file\n"
#endif

namespace
{
bool sameValue(float a, float b)
{
  return a == b || (std::isnan(a) && std::isnan(b));
}

bool sameNodes(const octomap::OcTree& a, const octomap::OcTreeNode* na, const spatial_change_detection::CompactOcTree& b,
               const spatial_change_detection::CompactOcTreeNode* nb)
{
  if (!sameValue(na->getLogOdds(), nb->getLogOdds()) || a.nodeHasChildren(na) != b.nodeHasChildren(nb))
    return false;
  if (!a.nodeHasChildren(na))
    return true;
  for (unsigned pos = 0; pos < 8; ++pos)
  {
    if (a.nodeChildExists(na, pos) != b.nodeChildExists(nb, pos))
      return false;
    if (a.nodeChildExists(na, pos) && !sameNodes(a, a.getNodeChild(na, pos), b, b.getNodeChild(nb, pos)))
      return false;
  }
  return true;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  const std::string& path = scd_fuzz::writeInput(".octree", FUZZ_FIRST_LINE, data, size);
  std::string error;
  std::unique_ptr<octomap::OcTree> tree = spatial_change_detection::readOcTreeFile(path, &error);
  std::string compact_error;
  const auto compact = spatial_change_detection::readCompactOcTreeFile(path, &compact_error);
  if (!tree)
  {
    if (error.empty() || compact || compact_error.empty())
      std::abort();  // every refusal must say why, and both readers refuse the same files
    return 0;
  }
  if (!compact || (tree->getRoot() == nullptr) != (compact->getRoot() == nullptr) ||
      (tree->getRoot() && (tree->size() != compact->size() ||
                           !sameNodes(*tree, tree->getRoot(), *compact, compact->getRoot()))))
    std::abort();
  std::size_t leaves = 0, occupied = 0;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
  {
    ++leaves;
    occupied += tree->isNodeOccupied(*it) ? 1 : 0;
  }
  if (leaves != tree->getNumLeafNodes())
    std::abort();
  std::string bytes;
  if (!spatial_change_detection::encodeTree(*tree, true, &bytes, &error))
    std::abort();
  if (leaves == 0)
    return 0;  // an empty tree writes no body, which decodeTree refuses by design
  if (!tree->nodeHasChildren(tree->getRoot()))
    return 0;  // the binary format carries no state for a bare root: it reads back as unknown
  auto again = spatial_change_detection::decodeTree("OcTree", tree->getResolution(), true, bytes.data(),
                                                    bytes.size(), &error);
  if (!again)
    std::abort();
  auto* octree = dynamic_cast<octomap::OcTree*>(again.get());
  std::size_t occupied_again = 0;
  for (auto it = octree->begin_leafs(), end = octree->end_leafs(); it != end; ++it)
    occupied_again += octree->isNodeOccupied(*it) ? 1 : 0;
  if (octree->getNumLeafNodes() != leaves || occupied_again != occupied)
    std::abort();
  return 0;
}
