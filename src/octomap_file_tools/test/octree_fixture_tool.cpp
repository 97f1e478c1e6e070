// Test helper built on liboctomap itself, so the Python tools are checked against the real library:
//   octree_fixture_tool write DIR        writes fixture trees as .ot and .bt (see writeFixtures)
//   octree_fixture_tool check FILE       loads FILE as liboctomap does; prints "id size res leaves occupied"
//   octree_fixture_tool leaves FILE      prints every leaf "x y z size occupied", sorted
//   octree_fixture_tool tobinary IN OUT  liboctomap's own .ot -> .bt conversion (reference output)
#include <octomap/ColorOcTree.h>
#include <octomap/octomap.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace
{
bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::unique_ptr<octomap::AbstractOccupancyOcTree> load(const std::string& path)
{
  if (endsWith(path, ".bt"))
  {
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(path))
      return nullptr;
    return tree;
  }
  std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(path));
  auto* occupancy = dynamic_cast<octomap::AbstractOccupancyOcTree*>(tree.get());
  if (occupancy == nullptr)
    return nullptr;
  tree.release();
  return std::unique_ptr<octomap::AbstractOccupancyOcTree>(occupancy);
}

// A mix of fine leaves, a fully pruned 8-cell block, free space and one isolated voxel.
void fillScene(octomap::OcTree& tree)
{
  const double res = tree.getResolution();
  auto cell = [res](int i) { return (i + 0.5) * res; };
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 8; ++j)
      tree.updateNode(octomap::point3d(cell(i), cell(j), cell(6)), true);
  // An aligned 32x32x8 block of free cells, so pruning leaves coarse nodes of several sizes.
  for (int i = -16; i < 16; ++i)
    for (int j = -16; j < 16; ++j)
      for (int k = -12; k < -4; ++k)
        tree.updateNode(octomap::point3d(cell(i), cell(j), cell(k)), false);
  for (int i = 20; i < 22; ++i)  // one aligned 2x2x2 block: a 2-resolution leaf
    for (int j = 0; j < 2; ++j)
      for (int k = -12; k < -10; ++k)
        tree.updateNode(octomap::point3d(cell(i), cell(j), cell(k)), false);
  tree.updateNode(octomap::point3d(1.5, -0.7, 0.9), true);
  tree.updateInnerOccupancy();
  tree.prune();
}

int writeFixtures(const std::string& dir)
{
  octomap::OcTree scene(0.05);
  fillScene(scene);
  octomap::OcTree empty(0.1);
  octomap::ColorOcTree color(0.1);
  color.updateNode(octomap::point3d(0.2, 0.2, 0.2), true)->setColor(200, 30, 10);
  color.updateNode(octomap::point3d(-0.2, 0.1, 0.0), false);
  bool ok = scene.write(dir + "/scene.ot") && scene.writeBinary(dir + "/scene.bt") &&
            empty.write(dir + "/empty.ot") && empty.writeBinary(dir + "/empty.bt") &&
            color.write(dir + "/color.ot");
  return ok ? 0 : 1;
}

int check(const std::string& path)
{
  auto tree = load(path);
  if (!tree)
    return 1;
  size_t leaves = 0, occupied = 0;
  auto* occ = dynamic_cast<octomap::OcTree*>(tree.get());
  if (occ != nullptr)
    for (auto it = occ->begin_leafs(); it != occ->end_leafs(); ++it, ++leaves)
      occupied += occ->isNodeOccupied(*it) ? 1 : 0;
  std::printf("%s %zu %g %zu %zu\n", tree->getTreeType().c_str(), tree->size(), tree->getResolution(), leaves,
              occupied);
  return 0;
}

int leaves(const std::string& path)
{
  auto tree = load(path);
  auto* occ = dynamic_cast<octomap::OcTree*>(tree.get());
  if (occ == nullptr)
    return 1;
  std::vector<std::string> lines;
  char buffer[128];
  for (auto it = occ->begin_leafs(); it != occ->end_leafs(); ++it)
  {
    std::snprintf(buffer, sizeof buffer, "%.4f %.4f %.4f %.4f %d", it.getX(), it.getY(), it.getZ(), it.getSize(),
                  occ->isNodeOccupied(*it) ? 1 : 0);
    lines.emplace_back(buffer);
  }
  std::sort(lines.begin(), lines.end());
  for (const auto& line : lines)
    std::cout << line << '\n';
  return 0;
}

int toBinary(const std::string& in, const std::string& out)
{
  auto tree = load(in);
  auto* occ = dynamic_cast<octomap::OcTree*>(tree.get());
  return occ != nullptr && occ->writeBinary(out) ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv)
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "write")
    return writeFixtures(args[1]);
  if (args.size() == 2 && args[0] == "check")
    return check(args[1]);
  if (args.size() == 2 && args[0] == "leaves")
    return leaves(args[1]);
  if (args.size() == 3 && args[0] == "tobinary")
    return toBinary(args[1], args[2]);
  std::cerr << "usage: octree_fixture_tool write DIR | check FILE | leaves FILE | tobinary IN.ot OUT.bt\n";
  return 2;
}
