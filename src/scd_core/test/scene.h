// Test helper: octrees built from boxes of free and occupied space.
#ifndef SCD_CORE_TEST_SCENE_H
#define SCD_CORE_TEST_SCENE_H

#include <cmath>
#include <memory>
#include <random>

#include <octomap/OcTree.h>

#include "scd_core/bounding_box.h"
#include "scd_core/cell.h"

namespace scd_test
{
using spatial_change_detection::Vec3;

/// Marks every voxel whose centre lies in [min, max) as free or occupied (one clean update each).
inline void fillBox(octomap::OcTree* tree, const Vec3& min, const Vec3& max, bool occupied)
{
  const double res = tree->getResolution();
  for (double x = min[0] + 0.5 * res; x < max[0]; x += res)
    for (double y = min[1] + 0.5 * res; y < max[1]; y += res)
      for (double z = min[2] + 0.5 * res; z < max[2]; z += res)
        tree->setNodeValue(x, y, z, occupied ? tree->getClampingThresMaxLog() : tree->getClampingThresMinLog(), true);
}

/// Inner nodes updated and pruned, as octomap_server leaves its tree.
inline void finish(octomap::OcTree* tree)
{
  tree->updateInnerOccupancy();
  tree->prune();
}

/// Free space over [min, max) of the given resolution [m].
inline std::unique_ptr<octomap::OcTree> freeSpace(double res, const Vec3& min, const Vec3& max)
{
  auto tree = std::make_unique<octomap::OcTree>(res);
  fillBox(tree.get(), min, max, false);
  return tree;
}

/// `count` random blocks of 1..8 voxels in a cube of `voxels` edge from the origin, aligned to
/// their size so that many prune into coarse leaves; each occupied with p_occupied, else free.
inline void addRandomBlocks(std::mt19937* rng, octomap::OcTree* tree, int voxels, int count, double p_occupied)
{
  const double res = tree->getResolution();
  std::uniform_int_distribution<int> size_exp(0, 3);
  std::bernoulli_distribution occupied(p_occupied);
  for (int i = 0; i < count; ++i)
  {
    const int size = 1 << size_exp(*rng);
    std::uniform_int_distribution<int> cell(0, voxels / size - 1);
    Vec3 min, max;
    for (int axis = 0; axis < 3; ++axis)
    {
      min[axis] = cell(*rng) * size * res;
      max[axis] = min[axis] + size * res;
    }
    fillBox(tree, min, max, occupied(*rng));
  }
}

/// `count` single voxels with weak evidence (log-odds between the clamping bounds), as few sensor
/// hits or misses leave them: what the probability margins act on.
inline void addWeakVoxels(std::mt19937* rng, octomap::OcTree* tree, int voxels, int count)
{
  const double res = tree->getResolution();
  const float values[] = { -1.2f, -0.6f, -0.3f, 0.2f, 0.5f, 1.0f };
  std::uniform_int_distribution<int> cell(0, voxels - 1), value(0, 5);
  for (int i = 0; i < count; ++i)
    tree->setNodeValue((cell(*rng) + 0.5) * res, (cell(*rng) + 0.5) * res, (cell(*rng) + 0.5) * res,
                       values[value(*rng)], true);
}

/// The finest cell of `tree`'s grid whose voxel holds the point, marked occupied.
inline spatial_change_detection::Cell cellAt(const octomap::OcTree& tree, double x, double y, double z)
{
  const octomap::OcTreeKey k = tree.coordToKey(x, y, z);
  spatial_change_detection::Cell c;
  c.index = { { k[0], k[1], k[2] } };
  c.occupied = true;
  return c;
}
}  // namespace scd_test

#endif
