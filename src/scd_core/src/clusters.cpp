#include "clusters.h"

#include <algorithm>
#include <vector>
#include <numeric>
#include <cstdint>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace spatial_change_detection
{
Cluster makeCluster(Kind kind, std::vector<Cell> cells, double resolution)
{
  std::sort(cells.begin(), cells.end());
  Cluster cluster;
  cluster.kind = kind;
  cluster.min.fill(std::numeric_limits<double>::infinity());
  cluster.max.fill(-std::numeric_limits<double>::infinity());
  Vec3 weighted{ { 0, 0, 0 } };
  for (const Cell& cell : cells)
  {
    const BoundingBox box = cell.box(resolution);
    const double volume = box.volume();
    const Vec3 lo = box.min(), hi = box.max();
    cluster.volume_m3 += volume;
    for (int i = 0; i < 3; ++i)
    {
      weighted[i] += volume * box.center()[i];
      cluster.min[i] = std::min(cluster.min[i], lo[i]);
      cluster.max[i] = std::max(cluster.max[i], hi[i]);
    }
  }
  for (int i = 0; i < 3; ++i)
    cluster.center[i] = cluster.volume_m3 > 0.0 ? weighted[i] / cluster.volume_m3 : 0.0;
  cluster.cell_count = cells.size();
  cluster.cells = std::move(cells);
  return cluster;
}

namespace
{
template <class Tree>
bool occupiedAt(const Tree& tree, double x, double y, double z)
{
  const auto* node = tree.search(x, y, z);
  return node && tree.isNodeOccupied(node);
}

/// The centre z of the support voxel below (x, y, from z downwards): through voxels `own` holds
/// occupied, the first where isSupport(x, y, z); NaN if none is reached.
template <class Tree, class IsSupport>
double supportBelow(const Tree& own, const IsSupport& isSupport, double x, double y, double z, double resolution,
                    int max_steps)
{
  for (int step = 0; step < max_steps; ++step, z -= resolution)
  {
    if (!occupiedAt(own, x, y, z))
      return std::numeric_limits<double>::quiet_NaN();  // the cluster's object ends here: floating
    if (isSupport(x, y, z))
      return z;
  }
  return std::numeric_limits<double>::quiet_NaN();
}
// Union-find over cell ids: the connected components of `fast` (the thesis flood fill is in
// algorithm_thesis.cpp, the reference it must agree with).
class UnionFind
{
public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t i)
  {
    while (parent_[i] != i)
      i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent_[std::max(a, b)] = std::min(a, b);
  }

private:
  std::vector<std::size_t> parent_;
};

/// Cell id of the cube at `depth` that contains the same-depth-as-`cell` cube at `index`.
std::uint64_t ancestorId(const std::array<std::uint32_t, 3>& index, int from_depth, int depth)
{
  Cell ancestor;
  ancestor.depth = depth;
  for (int i = 0; i < 3; ++i)
    ancestor.index[i] = index[i] >> (from_depth - depth);
  return ancestor.id();
}

/// Cell id -> index into the cells, open addressing with linear probing (no per-entry
/// allocation; the clustering's lookups dominate its cost).
class CellIndex
{
public:
  explicit CellIndex(std::size_t n)
  {
    std::size_t capacity = 16;
    while (capacity < 2 * n)
      capacity *= 2;
    mask_ = capacity - 1;
    slots_.assign(capacity, Slot{ kEmpty, 0 });
  }
  /// Keeps the first index given for an id.
  void insert(std::uint64_t id, std::size_t index)
  {
    for (std::size_t at = slotOf(id);; at = (at + 1) & mask_)
    {
      if (slots_[at].id == id)
        return;
      if (slots_[at].id == kEmpty)
      {
        slots_[at] = Slot{ id, index };
        return;
      }
    }
  }
  /// @return false if the id is absent.
  bool find(std::uint64_t id, std::size_t* index) const
  {
    for (std::size_t at = slotOf(id);; at = (at + 1) & mask_)
    {
      if (slots_[at].id == id)
      {
        *index = slots_[at].index;
        return true;
      }
      if (slots_[at].id == kEmpty)
        return false;
    }
  }

private:
  // Cell ids use bits 0..52 only.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{ 0 };
  struct Slot
  {
    std::uint64_t id;
    std::size_t index;
  };
  std::size_t slotOf(std::uint64_t id) const
  {
    return static_cast<std::size_t>((id * 0x9E3779B97F4A7C15ull) >> 32) & mask_;
  }
  std::size_t mask_ = 0;
  std::vector<Slot> slots_;
};

/// Offset k = (dx + 1) + 3 (dy + 1) + 9 (dz + 1) as (dx, dy, dz); 26 - k is its opposite.
constexpr std::array<std::array<int, 3>, 27> kOffsets = [] {
  std::array<std::array<int, 3>, 27> table{};
  for (int k = 0; k < 27; ++k)
    table[k] = { { k % 3 - 1, k / 3 % 3 - 1, k / 9 - 1 } };
  return table;
}();

/// Unites cell i with every cell of equal or coarser size touching it; the finer side of each
/// neighbour pair always finds the coarser one, so all pairs are seen. An equal-size pair is seen
/// from both sides, so equal sizes are looked up in the 13 offsets before (0, 0, 0) only.
void uniteNeighbours(const std::vector<Cell>& cells, std::size_t i, const CellIndex& ids,
                     const std::vector<int>& depths, UnionFind* sets)
{
  const Cell& cell = cells[i];
  const std::int64_t limit = std::int64_t{ 1 } << cell.depth;
  for (int offset = 0; offset < 27; ++offset)
  {
    if (offset == 13)
      continue;  // (0, 0, 0): the cell itself
    std::array<std::uint32_t, 3> index;
    bool inside = true;
    for (int axis = 0; axis < 3; ++axis)
    {
      const std::int64_t value = static_cast<std::int64_t>(cell.index[axis]) + kOffsets[offset][axis];
      inside = inside && value >= 0 && value < limit;
      index[axis] = static_cast<std::uint32_t>(value);
    }
    if (!inside)
      continue;
    for (int depth : depths)
    {
      if (depth > cell.depth || (depth == cell.depth && offset > 13))
        continue;  // finer cells find this one themselves; the equal-size one finds it too
      std::size_t found;
      if (ids.find(ancestorId(index, cell.depth, depth), &found))
      {
        sets->unite(i, found);
        break;  // disjoint cells: only one can contain this position
      }
    }
  }
}

std::vector<std::vector<std::size_t>> groups(std::size_t n, UnionFind* sets)
{
  constexpr std::size_t kNone = ~std::size_t{ 0 };
  std::vector<std::size_t> slot(n, kNone);  // group of each set root (roots are cell indices)
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t i = 0; i < n; ++i)
  {
    std::size_t& group = slot[sets->find(i)];
    if (group == kNone)
    {
      group = out.size();
      out.emplace_back();
    }
    out[group].push_back(i);
  }
  return out;
}
/// setExtentCenter for either tree type (OcTree, CompactOcTree) and either support test.
template <class Tree, class IsSupport>
void extentCenterIn(Cluster* cluster, double resolution, const Tree* own, const IsSupport& isSupport, int max_steps)
{
  for (int i = 0; i < 3; ++i)
    cluster->center[i] = 0.5 * (cluster->min[i] + cluster->max[i]);
  if (!own || cluster->cells.empty())
    return;
  // Votes per support height, counted in voxels below the bottom (integers: exact ties).
  std::map<int, std::size_t> votes;
  const double bottom = cluster->min[2];
  for (const Cell& cell : cluster->cells)
  {
    const BoundingBox box = cell.box(resolution);
    if (box.min()[2] > bottom + 0.5 * resolution)
      continue;  // not in the lowest layer
    const double z = supportBelow(*own, isSupport, box.center()[0], box.center()[1], bottom - 0.5 * resolution,
                                  resolution, max_steps);
    if (!std::isnan(z))
      ++votes[static_cast<int>(std::lround((bottom - 0.5 * resolution - z) / resolution))];
  }
  if (votes.empty())
    return;
  auto best = votes.begin();
  for (auto it = votes.begin(); it != votes.end(); ++it)
    if (it->second > best->second)
      best = it;  // std::map is ordered by depth: ties keep the highest support
  const double support_centre = bottom - 0.5 * resolution - best->first * resolution;
  const double top_centre = cluster->max[2] - 0.5 * resolution;
  cluster->center[2] = 0.5 * (support_centre + top_centre);
}

}  // namespace

void setExtentCenter(Cluster* cluster, double resolution, const octomap::OcTree* own, const octomap::OcTree* other,
                     int max_steps)
{
  const auto inOther = [other](double x, double y, double z) { return occupiedAt(*other, x, y, z); };
  extentCenterIn(cluster, resolution, other ? own : nullptr, inOther, max_steps);
}

void setExtentCenter(Cluster* cluster, double resolution, const CompactOcTree* own, const CompactOcTree* other,
                     int max_steps)
{
  const auto inOther = [other](double x, double y, double z) { return occupiedAt(*other, x, y, z); };
  extentCenterIn(cluster, resolution, other ? own : nullptr, inOther, max_steps);
}

void setRegionExtentCenter(Cluster* cluster, double resolution, const octomap::OcTree& target, double floor_z,
                           int max_steps)
{
  const auto belowFloor = [floor_z](double, double, double z) { return z < floor_z; };
  extentCenterIn(cluster, resolution, &target, belowFloor, max_steps);
}

bool bigEnough(const Cluster& cluster, double resolution, const DetectionConfig& config)
{
  const Vec3& lo = cluster.min;
  const Vec3& hi = cluster.max;
  std::array<double, 3> sides = { hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] };
  std::sort(sides.begin(), sides.end());
  // Cells are whole cubes of leaves, so the summed volume counts the leaves exactly.
  const double leaves = cluster.volume_m3 / (resolution * resolution * resolution);
  return cluster.volume_m3 >= config.volume_threshold_m3 && sides[2] + 1e-9 >= config.min_extent_m &&
         sides[1] + 1e-9 >= config.min_width_m && leaves + 0.5 >= config.min_cells;
}

void clusterAndFilter(const DetectionAlgorithm& algorithm, Kind kind, const std::vector<Cell>& cells,
                      double resolution, const DetectionConfig& config, std::vector<Cluster>* out)
{
  for (const std::vector<std::size_t>& group : algorithm.cluster(cells, resolution))
  {
    std::vector<Cell> members;
    members.reserve(group.size());
    for (std::size_t i : group)
      members.push_back(cells[i]);
    Cluster cluster = makeCluster(kind, std::move(members), resolution);
    if (bigEnough(cluster, resolution, config))
      out->push_back(std::move(cluster));
  }
}

void sortClusters(std::vector<Cluster>* clusters)
{
  std::sort(clusters->begin(), clusters->end(), [](const Cluster& a, const Cluster& b) {
    return std::make_tuple(static_cast<int>(a.kind), -a.volume_m3, a.center[0], a.center[1], a.center[2], a.region_id) <
           std::make_tuple(static_cast<int>(b.kind), -b.volume_m3, b.center[0], b.center[1], b.center[2], b.region_id);
  });
}

std::vector<std::vector<std::size_t>> connectedComponents(const std::vector<Cell>& cells)
{
  CellIndex ids(cells.size());
  std::vector<bool> has_depth(kMaxDepth + 1, false);
  for (std::size_t i = 0; i < cells.size(); ++i)
  {
    ids.insert(cells[i].id(), i);
    has_depth[cells[i].depth] = true;
  }
  std::vector<int> depths;  // finest first: most cells sit there
  for (int depth = kMaxDepth; depth >= 0; --depth)
    if (has_depth[depth])
      depths.push_back(depth);
  UnionFind sets(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
    uniteNeighbours(cells, i, ids, depths, &sets);
  return groups(cells.size(), &sets);
}

}  // namespace spatial_change_detection
