#include "scd_core/builder/box_clear.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "key_cube.h"

namespace spatial_change_detection
{
namespace builder
{
namespace
{
struct KeyRange
{
  unsigned lo[3], hi[3];  // inclusive
};

/** Max-depth voxels a subtree knows: a leaf at depth d stands for 8^(16 - d) of them. */
std::size_t knownVoxels(const octomap::OcTree& tree, const octomap::OcTreeNode* node, unsigned size)
{
  if (!tree.nodeHasChildren(node))
    return std::size_t(size) * size * size;
  std::size_t n = 0;
  for (unsigned i = 0; i < 8; ++i)
    if (tree.nodeChildExists(node, i))
      n += knownVoxels(tree, tree.getNodeChild(node, i), size / 2);
  return n;
}

/**
 * Makes node a leaf without a child array, through the public API: deleteNodeChild frees only the
 * child node itself (a child's own children and child array would leak), while pruneNode frees 8
 * equal leaf children and the array. So every missing child is created, every child made a leaf,
 * all set equal, and the node pruned.
 */
void collapse(octomap::OcTree& tree, octomap::OcTreeNode* node)
{
  for (unsigned i = 0; i < 8; ++i)
  {
    octomap::OcTreeNode* child =
        tree.nodeChildExists(node, i) ? tree.getNodeChild(node, i) : tree.createNodeChild(node, i);
    if (tree.nodeHasChildren(child))
      collapse(tree, child);
    child->setLogOdds(0.f);
  }
  tree.pruneNode(node);
}

/** @return true if the caller must delete node (then a leaf): all of it lies in the box, or nothing of it is left. */
bool clearRecurs(octomap::OcTree& tree, octomap::OcTreeNode* node, const KeyCube& cube, const KeyRange& box,
                 std::size_t* removed)
{
  if (cube.inside(box))
  {
    *removed += knownVoxels(tree, node, cube.size);
    if (tree.nodeHasChildren(node))
      collapse(tree, node);
    return true;
  }
  // Only a cube larger than one voxel can cross the box face, so a leaf here is a pruned one.
  if (!tree.nodeHasChildren(node))
    tree.expandNode(node);
  for (unsigned i = 0; i < 8; ++i)
  {
    const KeyCube c = cube.child(i);
    if (tree.nodeChildExists(node, i) && c.overlaps(box) &&
        clearRecurs(tree, tree.getNodeChild(node, i), c, box, removed))
      tree.deleteNodeChild(node, i);
  }
  if (!tree.nodeHasChildren(node))
  {
    collapse(tree, node);  // frees the now empty child array
    return true;
  }
  node->updateOccupancyChildren();
  return false;
}

octomap::OcTreeKey cornerKey(const octomap::OcTree& tree, const octomap::point3d& p, const char* name)
{
  octomap::OcTreeKey k;
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()) || !tree.coordToKeyChecked(p, k))
    throw std::invalid_argument(std::string("box ") + name + " is not finite or outside the tree's coordinate range");
  return k;
}
}  // namespace

std::size_t clearBox(octomap::OcTree& tree, const octomap::point3d& min, const octomap::point3d& max)
{
  static const char* const kAxis[3] = { "x", "y", "z" };
  for (unsigned a = 0; a < 3; ++a)
    if (min(a) > max(a))
      throw std::invalid_argument(std::string("box min must be <= max on every axis (") + kAxis[a] + ": min " +
                                  std::to_string(min(a)) + " > max " + std::to_string(max(a)) + " m)");
  const octomap::OcTreeKey lo = cornerKey(tree, min, "min"), hi = cornerKey(tree, max, "max");
  octomap::OcTreeNode* root = tree.getRoot();
  if (root == nullptr)
    return 0;
  const KeyRange box{ { lo[0], lo[1], lo[2] }, { hi[0], hi[1], hi[2] } };
  std::size_t removed = 0;
  if (clearRecurs(tree, root, KeyCube::root(), box, &removed))
    tree.clear();  // the root itself is not deletable through the public API
  return removed;
}

}  // namespace builder
}  // namespace spatial_change_detection
