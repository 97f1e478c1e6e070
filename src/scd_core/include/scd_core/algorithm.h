/**
 * @file algorithm.h
 * @brief The two interchangeable implementations of the expensive steps (overlap counting and
 *        clustering): `thesis` (the dissertation as written) and `fast`. ROS-free.
 */
#ifndef SCD_CORE_ALGORITHM_H
#define SCD_CORE_ALGORITHM_H

#include <cstddef>
#include <memory>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/cell.h"
#include "scd_core/detection_config.h"

namespace spatial_change_detection
{
/// Leaves of one tree overlapping a query box: how many are evidence (known) and how many of
/// those are occupied.
struct OverlapCount
{
  std::size_t known = 0;
  std::size_t occupied = 0;
};

/// The ratio test of SPEC §3: known leaves occupied in a fraction <= ratio (known == 0: the
/// other tree never observed the space, no evidence either way).
inline bool contradicts(const OverlapCount& count, double ratio)
{
  return count.known > 0 && static_cast<double>(count.occupied) / count.known <= ratio;
}

class DetectionAlgorithm
{
public:
  virtual ~DetectionAlgorithm() = default;
  virtual Algorithm kind() const = 0;

  /**
   * For each query cell (on `other`'s grid: same resolution), the leaves of `other` whose boxes
   * overlap it, whatever their sizes (one coarser leaf, or all finer leaves inside), counted as
   * `rule` classifies them.
   */
  virtual std::vector<OverlapCount> countOverlaps(const std::vector<Cell>& queries, const octomap::OcTree& other,
                                                  const EvidenceRule& rule) const = 0;

  /**
   * For each query cell: does a leaf of `other` that the tree classifies occupied overlap the
   * cell grown by ring_voxels (> 0) voxels on every side, but not the cell itself?
   */
  /**
   * The occupied cells of `tree` (Evidence::Occupied under `rule`, cut to `clip` if not null, as
   * occupiedCells gives them) whose countOverlaps in `other` fails the ratio test
   * (contradicts(count, ratio)), sorted. The default is exactly that composition; `fast`
   * overrides it with one walk over both trees that gives the same cells.
   */
  virtual std::vector<Cell> ratioContradicted(const octomap::OcTree& tree, const octomap::OcTree& other,
                                              const BoundingBox* clip, const EvidenceRule& rule, double ratio) const;

  /// Both directions at once: exceeding = ratioContradicted(target, model, clip, rule,
  /// exceeding_ratio), missing = ratioContradicted(model, target, clip, rule, missing_ratio).
  virtual void ratioContradictedBoth(const octomap::OcTree& model, const octomap::OcTree& target,
                                     const BoundingBox* clip, const EvidenceRule& rule, double exceeding_ratio,
                                     double missing_ratio, std::vector<Cell>* exceeding,
                                     std::vector<Cell>* missing) const;

  virtual std::vector<bool> occupiedNearby(const std::vector<Cell>& queries, const octomap::OcTree& other,
                                           int ring_voxels) const = 0;

  /// For each box (any size, not grid-aligned), the leaves of `tree` overlapping it, as `rule`
  /// classifies them.
  virtual std::vector<OverlapCount> countInBoxes(const std::vector<BoundingBox>& boxes, const octomap::OcTree& tree,
                                                 const EvidenceRule& rule) const = 0;

  /**
   * Connected components of the cells (pairwise disjoint, one grid of this resolution [m]) under
   * the neighbour rule (touch or overlap on every axis). Each component lists indices into cells.
   */
  virtual std::vector<std::vector<std::size_t>> cluster(const std::vector<Cell>& cells, double resolution) const = 0;
};

/// num_threads (>= 1) walk the two trees in ratioContradictedBoth; the rest runs on one.
std::unique_ptr<DetectionAlgorithm> makeFastAlgorithm(int num_threads = 1);
std::unique_ptr<DetectionAlgorithm> makeThesisAlgorithm();
std::unique_ptr<DetectionAlgorithm> makeAlgorithm(Algorithm algorithm, int num_threads = 1);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_ALGORITHM_H
