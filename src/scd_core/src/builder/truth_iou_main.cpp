// octree_truth_iou: how well a built octree matches scenario_sim's ground truth boxes.
//   octree_truth_iou TREE.ot|bt TRUTH.yaml [--types small_box,pallet] [--margin 0.1]
// Looks at known (observed) voxels near the selected objects (their AABBs grown by margin [m],
// except downwards, where their support is):
// G = known voxels overlapping an object, O = occupied known voxels; prints IoU(O, G), the share
// of G that is occupied and the share of known voxels outside the objects that is free. Unknown
// voxels (box interiors, occluded faces) count for neither side: only what was seen is judged.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>
#include <yaml-cpp/yaml.h>

namespace
{
struct Box
{
  octomap::point3d lo, hi;
};

std::vector<Box> loadBoxes(const std::string& path, const std::set<std::string>& types)
{
  std::vector<Box> boxes;
  for (const YAML::Node& o : YAML::LoadFile(path)["objects"])
  {
    if (!types.count(o["type"].as<std::string>()))
      continue;
    const YAML::Node a = o["aabb"];
    boxes.push_back({ octomap::point3d(a["min"][0].as<float>(), a["min"][1].as<float>(), a["min"][2].as<float>()),
                      octomap::point3d(a["max"][0].as<float>(), a["max"][1].as<float>(), a["max"][2].as<float>()) });
  }
  return boxes;
}

/** Chebyshev distance from p to the box (0 inside) [m]. */
double distance(const Box& b, const octomap::point3d& p)
{
  double d = 0.;
  for (unsigned i = 0; i < 3; ++i)
    d = std::max(d, std::max(double(b.lo(i) - p(i)), double(p(i) - b.hi(i))));
  return d;
}

std::unique_ptr<octomap::OcTree> loadTree(const std::string& path)
{
  if (path.size() > 3 && path.substr(path.size() - 3) == ".bt")
  {
    auto t = std::make_unique<octomap::OcTree>(0.1);
    return t->readBinary(path) ? std::move(t) : nullptr;
  }
  return std::unique_ptr<octomap::OcTree>(dynamic_cast<octomap::OcTree*>(octomap::AbstractOcTree::read(path)));
}

std::set<std::string> splitTypes(const std::string& s)
{
  std::set<std::string> out;
  std::stringstream in(s);
  for (std::string t; std::getline(in, t, ',');)
    out.insert(t);
  return out;
}
}  // namespace

int main(int argc, char** argv)
{
  if (argc < 3)
  {
    std::cerr << "usage: octree_truth_iou TREE.ot|bt TRUTH.yaml [--types small_box,pallet] [--margin 0.1]\n";
    return 2;
  }
  std::string types = "small_box,pallet";
  double margin = 0.1;
  for (int i = 3; i + 1 < argc; i += 2)
  {
    if (std::string(argv[i]) == "--types")
      types = argv[i + 1];
    else if (std::string(argv[i]) == "--margin")
      margin = std::stod(argv[i + 1]);
  }
  auto tree = loadTree(argv[1]);
  if (!tree)
  {
    std::cerr << "octree_truth_iou: cannot read " << argv[1] << "\n";
    return 1;
  }
  const std::vector<Box> boxes = loadBoxes(argv[2], splitTypes(types));
  tree->expand();  // every known voxel becomes a max-depth leaf
  const double half = 0.5 * tree->getResolution();
  std::unordered_set<std::uint64_t> seen;
  std::size_t inter = 0, uni = 0, truth = 0, outside = 0, outside_free = 0;
  for (const Box& b : boxes)
  {
    // Not below the object: what it stands on (shelf, floor) is occupied but not in the truth.
    const octomap::point3d lo(b.lo.x() - margin, b.lo.y() - margin, b.lo.z()), hi = b.hi + octomap::point3d(margin, margin, margin);
    for (auto it = tree->begin_leafs_bbx(lo, hi); it != tree->end_leafs_bbx(); ++it)
    {
      const octomap::OcTreeKey k = it.getKey();
      if (!seen.insert(std::uint64_t(k[0]) | (std::uint64_t(k[1]) << 16) | (std::uint64_t(k[2]) << 32)).second)
        continue;
      bool in_truth = false;
      for (const Box& other : boxes)
        in_truth = in_truth || distance(other, it.getCoordinate()) <= half;
      const bool occ = tree->isNodeOccupied(*it);
      truth += in_truth;
      inter += in_truth && occ;
      uni += in_truth || occ;
      outside += !in_truth;
      outside_free += !in_truth && !occ;
    }
  }
  std::printf("objects %zu iou %.4f truth_occupied %.4f outside_free %.4f known_truth_voxels %zu\n", boxes.size(),
              uni ? double(inter) / uni : 0., truth ? double(inter) / truth : 0.,
              outside ? double(outside_free) / outside : 0., truth);
  return boxes.empty() || truth == 0 ? 3 : 0;
}
