#include "clusters.h"

#include <algorithm>
#include <limits>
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

void clusterAndFilter(const DetectionAlgorithm& algorithm, Kind kind, const std::vector<Cell>& cells,
                      double resolution, double volume_threshold_m3, std::vector<Cluster>* out)
{
  for (const std::vector<std::size_t>& group : algorithm.cluster(cells, resolution))
  {
    std::vector<Cell> members;
    members.reserve(group.size());
    for (std::size_t i : group)
      members.push_back(cells[i]);
    Cluster cluster = makeCluster(kind, std::move(members), resolution);
    if (cluster.volume_m3 >= volume_threshold_m3)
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

}  // namespace spatial_change_detection
