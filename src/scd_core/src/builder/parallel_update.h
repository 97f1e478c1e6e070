/**
 * @file parallel_update.h
 * @brief applySortedUpdates on several threads, each updating its own subtrees (private to
 *        scd_builder).
 */
#ifndef SCD_CORE_BUILDER_PARALLEL_UPDATE_H
#define SCD_CORE_BUILDER_PARALLEL_UPDATE_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <octomap/OcTree.h>

#include "scd_core/builder/fast_integrator.h"

namespace spatial_change_detection
{
namespace builder
{
/** Sorted update codes [b, e). */
struct CodeRange
{
  const std::uint64_t* b;
  const std::uint64_t* e;
};

/**
 * Gives the same tree (structure, node count, every value) and the same changes, in the same
 * order, as applySortedUpdates. The levels above kSplitDepth are descended on the calling thread,
 * creating or expanding every node on the way as the sequential descent would, so below them the
 * subtrees share no node; threads then take the subtrees' code ranges as they go, each creating
 * and deleting nodes through its own empty OcTree (liboctomap's node counter is a plain size_t
 * in the tree, which threads must not share), and finally the levels above are re-evaluated and
 * pruned bottom-up and the threads' node counts added to the tree's. Keeps its buffers between
 * calls. liboctomap's own change detection (enableChangeDetection) is not fed, as with
 * applySortedUpdates. The threads' trees are plain OcTrees: for a subclass that overrode
 * expandNode or pruneNode (OcTree itself does not) the threads would not call its versions.
 */
class ParallelUpdate
{
public:
  /** Nodes at this depth (32^3 voxels) are the units the threads share out. */
  static constexpr unsigned kSplitDepth = 11;

  ParallelUpdate();
  ~ParallelUpdate();
  ParallelUpdate(const ParallelUpdate&) = delete;
  ParallelUpdate& operator=(const ParallelUpdate&) = delete;

  /** applySortedUpdates(tree, codes, changes) on `threads` threads (1: that call itself). */
  void apply(octomap::OcTree& tree, const std::vector<std::uint64_t>& codes, int threads,
             std::vector<CellChange>* changes = nullptr);
  /**
   * The same for the codes of several ranges, as if concatenated: ascending, each range inside
   * one node at kSplitDepth and no two in the same node (the grid's read-out pieces are such
   * nodes), so no one needs to copy them into one list. On any number of threads >= 1.
   */
  void apply(octomap::OcTree& tree, std::vector<CodeRange> ranges, int threads,
             std::vector<CellChange>* changes = nullptr);

private:
  class NodeCounter;
  struct Task
  {
    octomap::OcTreeNode* node;
    bool created;
    CodeRange codes;
    std::size_t parent;  // index into frames_
    bool changed;
  };
  struct Frame
  {
    octomap::OcTreeNode* node;
    std::size_t parent;  // index into frames_, kNoParent for the root
    bool changed;
  };

  void plan(octomap::OcTree& tree, octomap::OcTreeNode* node, unsigned depth, bool created, const CodeRange* b,
            const CodeRange* e, std::size_t parent);
  void finish(octomap::OcTree& tree);

  std::vector<std::unique_ptr<NodeCounter>> counters_;  // one per thread
  std::vector<Task> tasks_;                             // in code order
  std::vector<Frame> frames_;                           // the nodes above kSplitDepth, in pre-order
  std::vector<std::vector<CellChange>> task_changes_;   // per task, concatenated in task order
  std::vector<CodeRange> ranges_;                       // a flat list split at kSplitDepth nodes
};

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_PARALLEL_UPDATE_H
