// `thesis`: the dissertation's algorithm as written (§4.3.2, §4.3.3), kept as the reference.
// Comparison: for every query box, iterate over the boxes of all leaves of the other tree and
// count those that overlap (nested iteration, O(N * M)). Clustering: a queue of all cells; pop a
// seed, flood it by scanning the remaining queue for neighbours of each flooded cell (O(N^2)).
// The one deliberate difference from the text: the flood is transitive (neighbours of
// neighbours join), which is what "flood fill" and the published figures show. The extensions
// (tolerance ring, probability margins) are done the same brute-force way: every leaf box is
// tested against the query box grown by the tolerance.
#include <list>
#include <memory>
#include <vector>

#include "scd_core/algorithm.h"

namespace spatial_change_detection
{
namespace
{
struct LeafBox
{
  BoundingBox box;
  bool occupied;  ///< the tree's classification (blocks in the tolerance ring)
  Evidence evidence;
};

std::vector<LeafBox> allLeafBoxes(const octomap::OcTree& tree, const EvidenceRule& rule)
{
  std::vector<LeafBox> leaves;
  const double resolution = tree.getResolution();
  forEachLeaf(tree, nullptr,
              [&](const Cell& leaf) { leaves.push_back({ leaf.box(resolution), leaf.occupied, rule.classify(leaf) }); });
  return leaves;
}

OverlapCount countOverlapping(const BoundingBox& query, const std::vector<LeafBox>& leaves)
{
  OverlapCount count;
  for (const LeafBox& leaf : leaves)
  {
    if (query.overlaps(leaf.box))
    {
      count.known += leaf.evidence != Evidence::None ? 1 : 0;
      count.occupied += leaf.evidence == Evidence::Occupied ? 1 : 0;
    }
  }
  return count;
}

/// An occupied leaf overlapping `ring` (the query grown by the tolerance) but not the query.
bool occupiedInRing(const BoundingBox& query, const BoundingBox& ring, const std::vector<LeafBox>& leaves)
{
  for (const LeafBox& leaf : leaves)
  {
    if (leaf.occupied && ring.overlaps(leaf.box) && !query.overlaps(leaf.box))
      return true;
  }
  return false;
}

class ThesisAlgorithm : public DetectionAlgorithm
{
public:
  Algorithm kind() const override { return Algorithm::Thesis; }

  std::vector<OverlapCount> countOverlaps(const std::vector<Cell>& queries, const octomap::OcTree& other,
                                          const EvidenceRule& rule) const override
  {
    const std::vector<LeafBox> leaves = allLeafBoxes(other, rule);
    std::vector<OverlapCount> counts;
    counts.reserve(queries.size());
    for (const Cell& query : queries)
      counts.push_back(countOverlapping(query.box(other.getResolution()), leaves));
    return counts;
  }

  std::vector<bool> occupiedNearby(const std::vector<Cell>& queries, const octomap::OcTree& other,
                                   int ring_voxels) const override
  {
    const std::vector<LeafBox> leaves = allLeafBoxes(other, EvidenceRule{});
    const double resolution = other.getResolution(), grow = 2.0 * ring_voxels * resolution;
    std::vector<bool> nearby(queries.size());
    for (std::size_t i = 0; i < queries.size(); ++i)
    {
      const BoundingBox box = queries[i].box(resolution);
      const Vec3& size = box.size();
      const BoundingBox ring(box.center(), { size[0] + grow, size[1] + grow, size[2] + grow });
      nearby[i] = occupiedInRing(box, ring, leaves);
    }
    return nearby;
  }

  std::vector<OverlapCount> countInBoxes(const std::vector<BoundingBox>& boxes, const octomap::OcTree& tree,
                                         const EvidenceRule& rule) const override
  {
    const std::vector<LeafBox> leaves = allLeafBoxes(tree, rule);
    std::vector<OverlapCount> counts;
    counts.reserve(boxes.size());
    for (const BoundingBox& box : boxes)
      counts.push_back(countOverlapping(box, leaves));
    return counts;
  }

  std::vector<std::vector<std::size_t>> cluster(const std::vector<Cell>& cells, double resolution) const override
  {
    // Grid-aligned cells either touch exactly or are >= one voxel apart: any slack well below
    // a voxel gives the same neighbours; this one only absorbs rounding.
    const double tolerance_m = 1e-3 * resolution;
    std::vector<BoundingBox> boxes;
    boxes.reserve(cells.size());
    for (const Cell& cell : cells)
      boxes.push_back(cell.box(resolution));
    std::list<std::size_t> queue;
    for (std::size_t i = 0; i < cells.size(); ++i)
      queue.push_back(i);
    std::vector<std::vector<std::size_t>> clusters;
    while (!queue.empty())
    {
      std::vector<std::size_t> flood{ queue.front() };
      queue.pop_front();
      for (std::size_t k = 0; k < flood.size(); ++k)
      {
        for (auto it = queue.begin(); it != queue.end();)
        {
          if (boxes[flood[k]].isNeighbour(boxes[*it], tolerance_m))
          {
            flood.push_back(*it);
            it = queue.erase(it);
          }
          else
          {
            ++it;
          }
        }
      }
      clusters.push_back(std::move(flood));
    }
    return clusters;
  }
};
}  // namespace

std::unique_ptr<DetectionAlgorithm> makeThesisAlgorithm()
{
  return std::make_unique<ThesisAlgorithm>();
}

}  // namespace spatial_change_detection
