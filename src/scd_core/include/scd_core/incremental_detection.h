/**
 * @file incremental_detection.h
 * @brief Incremental cycles of the octree mode: after a full comparison, a new target that
 *        differs only inside a few boxes is re-compared only there (plus the margin the
 *        tolerance ring needs), keeping the earlier inconsistent cells elsewhere, then the
 *        clusters are rebuilt. Gives exactly detectOctreeChanges' result. ROS-free.
 */
#ifndef SCD_CORE_INCREMENTAL_DETECTION_H
#define SCD_CORE_INCREMENTAL_DETECTION_H

#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/bounding_box.h"
#include "scd_core/cell.h"
#include "scd_core/detection_config.h"
#include "scd_core/types.h"

namespace spatial_change_detection
{
/**
 * Keeps the inconsistent cells of the last comparison (after the ratio test and the tolerance
 * ring, before the line of sight) so that update() can replace only those near a change. The
 * model and the config must stay the same between compareAll() and the update()s (call reset(),
 * or compareAll(), when either changes); a different model object is noticed and compared in full.
 */
class IncrementalDetector
{
public:
  /// Margins around each changed box [voxels]; negative = what exactness needs (the defaults).
  /// Smaller ones exist for the test that shows they are needed.
  struct Margins
  {
    int exceeding_voxels = -1;  ///< needed: 0 (+1 against rounding of the box edges)
    int missing_voxels = -1;    ///< needed: the tolerance ring in voxels (+1 likewise)
  };

  IncrementalDetector() = default;
  explicit IncrementalDetector(const Margins& margins) : margins_(margins) {}

  /// detectOctreeChanges(model, target, config), remembering its cells.
  DetectionResult compareAll(const octomap::OcTree& model, const octomap::OcTree& target,
                             const DetectionConfig& config);

  /**
   * The result of detectOctreeChanges(model, target, config) for a target that differs from the
   * one last compared only by leaves (appeared, vanished or changed value, in the old tree or the
   * new) lying inside `changed_m` (boxes [m], in the trees' frame): only the leaves near the boxes
   * are compared. Falls back to compareAll() (and says so in *incremental = false) when there was
   * no earlier comparison, the model object differs, or registration is on (it moves the whole
   * target).
   */
  DetectionResult update(const octomap::OcTree& model, const octomap::OcTree& target, const DetectionConfig& config,
                         const std::vector<BoundingBox>& changed_m, bool* incremental = nullptr);

  /// Forget the last comparison: the next update() compares in full.
  void reset() { ready_ = false; }
  bool ready() const { return ready_; }

private:
  /// Line of sight, clustering, filters, centres and order, as detectOctreeChanges does them.
  DetectionResult finish(const octomap::OcTree& model, const octomap::OcTree& target, const DetectionConfig& config,
                         double compare_s);

  Margins margins_;
  bool ready_ = false;
  const octomap::OcTree* model_ = nullptr;
  std::vector<Cell> exceeding_, missing_;  ///< sorted, unique
};

}  // namespace spatial_change_detection

#endif  // SCD_CORE_INCREMENTAL_DETECTION_H
