#include "synthetic_scene.h"

#include <algorithm>

namespace scd_bench
{
namespace
{
using spatial_change_detection::Cell;
using spatial_change_detection::Vec3;

constexpr double kRackPitchM = 1.4;  // rack width 1.2 m + 0.2 m gap
// Rows of racks, each with its aisle in front: keeps a warehouse-sized map inside the octree's
// +-655 m key range at 2 cm (one row of 1024 racks would be 1.4 km long).
constexpr int kRacksPerRow = 64;
constexpr double kRowPitchM = 2.0;  // aisle 1.2 m + rack 0.6 m + 0.2 m gap

double rackX(int r) { return (r % kRacksPerRow) * kRackPitchM + 0.01; }
double rowY(int r) { return (r / kRacksPerRow) * kRowPitchM; }

/// OcTree whose root can be created directly (it is protected in liboctomap).
class DirectTree : public octomap::OcTree
{
public:
  using octomap::OcTree::OcTree;
  octomap::OcTreeNode* makeRoot()
  {
    if (!root)
    {
      root = new octomap::OcTreeNode();
      ++tree_size;
    }
    return root;
  }
};

std::vector<const BoundingBox*> overlapping(const BoundingBox& box, const std::vector<const BoundingBox*>& candidates)
{
  std::vector<const BoundingBox*> out;
  for (const BoundingBox* c : candidates)
    if (c->overlaps(box))
      out.push_back(c);
  return out;
}

/// 0 unknown, 1 free, 2 occupied, 3 mixed (subdivide).
int classify(const BoundingBox& box, const std::vector<const BoundingBox*>& objects,
             const std::vector<const BoundingBox*>& observed, int depth)
{
  if (depth == spatial_change_detection::kMaxDepth)
  {
    for (const BoundingBox* o : objects)
      if (o->containsPoint(box.center()))
        return 2;
    for (const BoundingBox* o : observed)
      if (o->containsPoint(box.center()))
        return 1;
    return 0;
  }
  for (const BoundingBox* o : objects)
    if (o->contains(box))
      return 2;
  if (observed.empty())
    return 0;
  if (objects.empty())
    for (const BoundingBox* o : observed)
      if (o->contains(box))
        return 1;
  return 3;
}

void build(DirectTree* tree, octomap::OcTreeNode* node, const Cell& cell, std::vector<const BoundingBox*> objects,
           std::vector<const BoundingBox*> observed)
{
  const BoundingBox box = cell.box(tree->getResolution());
  objects = overlapping(box, objects);
  observed = overlapping(box, observed);
  const int kind = classify(box, objects, observed, cell.depth);
  if (kind == 1 || kind == 2)
  {
    node->setLogOdds(kind == 2 ? tree->getClampingThresMaxLog() : tree->getClampingThresMinLog());
    return;
  }
  for (int pos = 0; pos < 8; ++pos)
  {
    const Cell child = cell.child(pos);
    const BoundingBox child_box = child.box(tree->getResolution());
    if (overlapping(child_box, observed).empty() && overlapping(child_box, objects).empty())
      continue;  // unknown: no node
    build(tree, tree->createNodeChild(node, pos), child, objects, observed);
  }
}

BoundingBox span(double x0, double y0, double z0, double x1, double y1, double z1)
{
  return BoundingBox::fromMinMax({ x0, y0, z0 }, { x1, y1, z1 }, spatial_change_detection::BoxState::Occupied);
}
}  // namespace

std::vector<BoundingBox> boxSlots(int racks)
{
  std::vector<BoundingBox> slots;
  for (int r = 0; r < racks; ++r)
  {
    const double x = rackX(r), y = rowY(r);
    for (double z : { 0.32, 1.02 })  // on the two lower shelves
      for (double dx : { 0.08, 0.45, 0.82 })
        slots.push_back(span(x + dx, y + 0.1, z, x + dx + 0.3, y + 0.5, z + 0.2));
  }
  return slots;
}

Scene rackScene(int racks)
{
  Scene scene;
  // Known space: per row, the aisle in front of the racks and the racks' own volume, 2.2 m high.
  for (int first = 0; first < racks; first += kRacksPerRow)
  {
    const double y = rowY(first), x_end = std::min(racks - first, kRacksPerRow) * kRackPitchM;
    scene.observed.push_back(BoundingBox::fromMinMax({ -0.2, y - 1.2, 0.0 }, { x_end, y + 0.7, 2.2 }));
  }
  for (int r = 0; r < racks; ++r)
  {
    const double x = rackX(r), y = rowY(r);
    for (double px : { x, x + 1.16 })
      for (double py : { y, y + 0.56 })
        scene.objects.push_back(span(px, py, 0.0, px + 0.04, py + 0.04, 2.0));  // uprights
    for (double z : { 0.3, 1.0, 1.7 })
      scene.objects.push_back(span(x, y, z, x + 1.2, y + 0.6, z + 0.02));  // shelves
  }
  // The floor is the last object (make_scenes relies on it).
  const std::vector<BoundingBox> slots = boxSlots(racks);
  scene.objects.insert(scene.objects.end(), slots.begin(), slots.end());
  const double floor_x = std::min(racks, kRacksPerRow) * kRackPitchM, floor_y = rowY(racks - 1);
  scene.objects.push_back(span(-0.2, -1.2, -0.04, floor_x, floor_y + 0.7, 0.0));  // floor
  return scene;
}

std::unique_ptr<octomap::OcTree> buildTree(const Scene& scene, double resolution)
{
  auto tree = std::make_unique<DirectTree>(resolution);
  std::vector<const BoundingBox*> objects, observed;
  for (const BoundingBox& b : scene.objects)
    objects.push_back(&b);
  for (const BoundingBox& b : scene.observed)
    observed.push_back(&b);
  Cell root;
  root.depth = 0;
  build(tree.get(), tree->makeRoot(), root, objects, observed);
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

}  // namespace scd_bench
