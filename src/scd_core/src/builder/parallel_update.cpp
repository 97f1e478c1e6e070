#include "parallel_update.h"

#include <algorithm>
#include <limits>

#include "batch_descent.h"
#include "morton_update.h"
#include "thread_team.h"

namespace spatial_change_detection
{
namespace builder
{
namespace
{
constexpr std::size_t kNoParent = std::numeric_limits<std::size_t>::max();
// Below this many updates the descent takes less time than starting a thread.
constexpr std::size_t kMinParallelCodes = 4096;
}  // namespace

/**
 * An empty OcTree whose node-making methods a thread calls on another tree's nodes: its counter
 * (protected in liboctomap, reachable from a subclass) then holds the nodes that thread created
 * minus those it deleted, modulo 2^64, which moveCountTo adds to the real tree's.
 */
class ParallelUpdate::NodeCounter : public octomap::OcTree
{
public:
  NodeCounter() : octomap::OcTree(1.)
  {
    tree_size = 0;
    size_changed = false;
  }

  void moveCountTo(octomap::OcTree& tree)
  {
    tree.*(&NodeCounter::tree_size) += tree_size;
    if (size_changed)
      tree.*(&NodeCounter::size_changed) = true;  // its cached metric bounds are stale
    tree_size = 0;
    size_changed = false;
  }
};

ParallelUpdate::ParallelUpdate() = default;
ParallelUpdate::~ParallelUpdate() = default;

void ParallelUpdate::apply(octomap::OcTree& tree, const std::vector<std::uint64_t>& codes, int threads,
                           std::vector<CellChange>* changes)
{
  if (threads <= 1 || codes.size() < kMinParallelCodes)
  {
    applySortedUpdates(tree, codes, changes);
    return;
  }
  // One range per node at kSplitDepth: its codes share the bits above that node's 15 key bits.
  constexpr unsigned kNodeShift = 3 * (descent_detail::kTreeDepth - kSplitDepth) + 1;
  ranges_.clear();
  const std::uint64_t* b = codes.data();
  const std::uint64_t* e = b + codes.size();
  for (const std::uint64_t* p = b; p != e;)
  {
    const std::uint64_t node = *p >> kNodeShift;
    const std::uint64_t* q = p + 1;
    while (q != e && (*q >> kNodeShift) == node)
      ++q;
    ranges_.push_back({ p, q });
    p = q;
  }
  apply(tree, ranges_, threads, changes);
}

void ParallelUpdate::apply(octomap::OcTree& tree, std::vector<CodeRange> ranges, int threads,
                           std::vector<CellChange>* changes)
{
  ranges.erase(std::remove_if(ranges.begin(), ranges.end(), [](const CodeRange& r) { return r.b == r.e; }),
               ranges.end());
  if (ranges.empty())
    return;
  ranges.front().b = ensureRoot(tree, ranges.front().b, changes);
  if (ranges.front().b == ranges.front().e)
    ranges.erase(ranges.begin());
  tasks_.clear();
  frames_.clear();
  plan(tree, tree.getRoot(), 0, false, ranges.data(), ranges.data() + ranges.size(), kNoParent);
  while (counters_.size() < std::size_t(threads))
    counters_.emplace_back(new NodeCounter);
  if (changes && task_changes_.size() < tasks_.size())
    task_changes_.resize(tasks_.size());
  forEachOnThreads(threads, tasks_.size(), [&](int t, std::size_t i) {
    Task& task = tasks_[i];
    std::vector<CellChange>* task_changes = changes ? &task_changes_[i] : nullptr;
    if (task_changes)
      task_changes->clear();
    task.changed = BatchDescent(tree, *counters_[t], task_changes)
                       .run(task.node, kSplitDepth, task.created, task.codes.b, task.codes.e);
  });
  for (int t = 0; t < threads; ++t)
    counters_[t]->moveCountTo(tree);
  finish(tree);
  if (changes)
    for (std::size_t i = 0; i < tasks_.size(); ++i)
      changes->insert(changes->end(), task_changes_[i].begin(), task_changes_[i].end());
}

/** BatchDescent::run above kSplitDepth, leaving each node at that depth (one range) as a task. */
void ParallelUpdate::plan(octomap::OcTree& tree, octomap::OcTreeNode* node, unsigned depth, bool created,
                          const CodeRange* b, const CodeRange* e, std::size_t parent)
{
  if (depth == kSplitDepth)
  {
    tasks_.push_back({ node, created, *b, parent, false });
    return;
  }
  BatchDescent descent(tree, tree, nullptr);
  if (std::all_of(b, e, [&](const CodeRange& r) { return descent.abortsEarly(node, created, r.b, r.e); }))
    return;
  const std::size_t self = frames_.size();
  frames_.push_back({ node, parent, false });
  bool made_child = false;
  descent.forEachChild(node, depth, created, b, e, [](const CodeRange* r) { return *r->b; },
                       [&](octomap::OcTreeNode* child, bool child_created, const CodeRange* p, const CodeRange* q) {
                         plan(tree, child, depth + 1, child_created, p, q, self);
                       },
                       &made_child);
  if (made_child)
    frames_[self].changed = true;
}

/** The end of BatchDescent::run for the nodes above kSplitDepth, children before parents. */
void ParallelUpdate::finish(octomap::OcTree& tree)
{
  for (const Task& task : tasks_)
    if (task.changed)
      frames_[task.parent].changed = true;
  BatchDescent descent(tree, tree, nullptr);
  // Pre-order reversed: every node comes after all of its descendants.
  for (std::size_t f = frames_.size(); f-- > 0;)
  {
    const Frame& frame = frames_[f];
    if (!frame.changed)
      continue;
    descent.reevaluate(frame.node);
    if (frame.parent != kNoParent)
      frames_[frame.parent].changed = true;
  }
}

}  // namespace builder
}  // namespace spatial_change_detection
