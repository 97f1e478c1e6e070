// Benchmark scenes: racks of boxes along an aisle, built straight into an octree (top-down, so
// free space becomes coarse leaves as octomap_server's pruning would leave it).
#ifndef SCD_CORE_BENCH_SYNTHETIC_SCENE_H
#define SCD_CORE_BENCH_SYNTHETIC_SCENE_H

#include <memory>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/bounding_box.h"
#include "scd_core/cell.h"

namespace scd_bench
{
using spatial_change_detection::BoundingBox;

struct Scene
{
  std::vector<BoundingBox> observed;  ///< known space (free unless an object is there)
  std::vector<BoundingBox> objects;   ///< occupied space
};

/// Racks (1.2 x 0.6 x 2.0 m, 4 uprights, 3 shelves, 2 levels of 3 boxes) along x, aisle in -y.
Scene rackScene(int racks);
/// Box slots of rackScene (for choosing what to add or remove).
std::vector<BoundingBox> boxSlots(int racks);
/// Octree of the scene at `resolution` [m], built top-down and pruned.
std::unique_ptr<octomap::OcTree> buildTree(const Scene& scene, double resolution);

}  // namespace scd_bench

#endif
