// octree_flips A.ot B.ot: how consistent two octrees of the same scene are. Counts max-depth
// voxels occupied in one tree and free in the other ("flips", the false positives a change
// detector would see between two recordings of an unchanged scene), per direction.
// Used by bench/builder/carve_stop.sh. Output: one line of key=value pairs.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

namespace
{
std::unique_ptr<octomap::OcTree> load(const std::string& path)
{
  std::unique_ptr<octomap::AbstractOcTree> t(octomap::AbstractOcTree::read(path));
  auto* oc = dynamic_cast<octomap::OcTree*>(t.get());
  if (!oc)
  {
    std::unique_ptr<octomap::OcTree> bt(new octomap::OcTree(0.1));
    if (!bt->readBinary(path))
      throw std::runtime_error("cannot read an OcTree from " + path);
    return bt;
  }
  t.release();
  return std::unique_ptr<octomap::OcTree>(oc);
}

struct Counts
{
  std::size_t occupied = 0, free = 0, occupied_there_free = 0, occupied_there_unknown = 0;
};

/** Leaves of a (expanded) against b. */
Counts compare(const octomap::OcTree& a, const octomap::OcTree& b)
{
  Counts c;
  for (auto it = a.begin_leafs(); it != a.end_leafs(); ++it)
  {
    if (!a.isNodeOccupied(*it))
    {
      ++c.free;
      continue;
    }
    ++c.occupied;
    const octomap::OcTreeNode* n = b.search(it.getKey());
    if (!n)
      ++c.occupied_there_unknown;
    else if (!b.isNodeOccupied(n))
      ++c.occupied_there_free;
  }
  return c;
}
}  // namespace

int main(int argc, char** argv)
{
  if (argc != 3)
  {
    std::cerr << "usage: octree_flips A.ot B.ot\n";
    return 2;
  }
  try
  {
    auto a = load(argv[1]), b = load(argv[2]);
    a->expand();
    b->expand();
    const Counts ab = compare(*a, *b), ba = compare(*b, *a);
    std::printf("occupied_a=%zu free_a=%zu occupied_b=%zu free_b=%zu occ_a_free_b=%zu occ_b_free_a=%zu "
                "flips=%zu occ_a_unknown_b=%zu occ_b_unknown_a=%zu\n",
                ab.occupied, ab.free, ba.occupied, ba.free, ab.occupied_there_free, ba.occupied_there_free,
                ab.occupied_there_free + ba.occupied_there_free, ab.occupied_there_unknown, ba.occupied_there_unknown);
  }
  catch (const std::exception& e)
  {
    std::cerr << "octree_flips: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
