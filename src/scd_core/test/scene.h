// Test helper: octrees built from boxes of free and occupied space.
#ifndef SCD_CORE_TEST_SCENE_H
#define SCD_CORE_TEST_SCENE_H

#include <cmath>
#include <memory>

#include <octomap/OcTree.h>

#include "scd_core/bounding_box.h"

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
}  // namespace scd_test

#endif
