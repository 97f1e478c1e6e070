#include "outputs.h"

#include <cstdint>
#include <cstdio>
#include <map>

namespace spatial_change_detection
{
namespace
{
geometry_msgs::Point point(const Vec3& v)
{
  geometry_msgs::Point p;
  p.x = v[0];
  p.y = v[1];
  p.z = v[2];
  return p;
}

std_msgs::ColorRGBA rgba(double r, double g, double b, double a)
{
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

/// Hot (red->yellow) for exceeding, cold (blue->green) for missing; t in [0, 1] spreads clusters.
std_msgs::ColorRGBA clusterColor(Kind kind, double t)
{
  return kind == Kind::Exceeding ? rgba(1.0, t, 0.0, 0.9) : rgba(0.0, t, 1.0 - 0.5 * t, 0.9);
}

visualization_msgs::Marker baseMarker(const CycleInfo& info, const std::string& ns, int id, int type)
{
  visualization_msgs::Marker m;
  m.header = info.header;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  return m;
}

visualization_msgs::Marker boxMarker(const CycleInfo& info, const std::string& ns, int id, const Vec3& center,
                                     const Vec3& size, const std_msgs::ColorRGBA& color)
{
  auto m = baseMarker(info, ns, id, visualization_msgs::Marker::CUBE);
  m.pose.position = point(center);
  m.scale.x = size[0];
  m.scale.y = size[1];
  m.scale.z = size[2];
  m.color = color;
  return m;
}

/// CUBE_LIST needs one scale per marker, so cells are grouped by size.
void addClusterCells(const Cluster& cluster, const std_msgs::ColorRGBA& color, const CycleInfo& info, int* id,
                     visualization_msgs::MarkerArray* out)
{
  if (cluster.cells.empty())  // a missing region: draw the region
  {
    Vec3 size, center = cluster.center;
    for (int i = 0; i < 3; ++i)
      size[i] = cluster.max[i] - cluster.min[i];
    out->markers.push_back(boxMarker(info, "cells", (*id)++, center, size, color));
    return;
  }
  std::map<int, visualization_msgs::Marker> by_depth;
  for (const Cell& cell : cluster.cells)
  {
    auto found = by_depth.find(cell.depth);
    if (found == by_depth.end())
    {
      auto m = baseMarker(info, "cells", 0, visualization_msgs::Marker::CUBE_LIST);
      m.scale.x = m.scale.y = m.scale.z = cell.size(info.resolution_m);
      m.color = color;
      found = by_depth.emplace(cell.depth, m).first;
    }
    found->second.points.push_back(point(cell.box(info.resolution_m).center()));
  }
  for (auto& entry : by_depth)
  {
    entry.second.id = (*id)++;
    out->markers.push_back(entry.second);
  }
}

visualization_msgs::Marker label(const Cluster& cluster, int index, const CycleInfo& info)
{
  auto m = baseMarker(info, "labels", index, visualization_msgs::Marker::TEXT_VIEW_FACING);
  m.pose.position = point(cluster.center);
  m.pose.position.z += 0.05;
  m.scale.z = 0.05;
  m.color = rgba(1, 1, 1, 1);
  char text[160];
  std::snprintf(text, sizeof(text), "%s %d%s%s\n%.4f m3", cluster.kind == Kind::Exceeding ? "E" : "M", index,
                cluster.region_id.empty() ? "" : " ", cluster.region_id.c_str(), cluster.volume_m3);
  m.text = text;
  return m;
}

visualization_msgs::Marker searchableWire(const BoundingBox& box, const CycleInfo& info)
{
  auto m = baseMarker(info, "searchable", 0, visualization_msgs::Marker::LINE_LIST);
  m.scale.x = 0.01;
  m.color = rgba(1, 1, 1, 0.8);
  const Vec3 lo = box.min(), hi = box.max();
  for (int axis = 0; axis < 3; ++axis)
    for (int corner = 0; corner < 4; ++corner)
    {
      Vec3 a = lo;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      a[u] = (corner & 1) ? hi[u] : lo[u];
      a[v] = (corner & 2) ? hi[v] : lo[v];
      Vec3 b = a;
      b[axis] = hi[axis];
      m.points.push_back(point(a));
      m.points.push_back(point(b));
    }
  return m;
}
}  // namespace

scd_msgs::InconsistencyArray toMsg(const DetectionResult& result, const CycleInfo& info)
{
  scd_msgs::InconsistencyArray msg;
  msg.header = info.header;
  msg.mode = info.regions_mode ? scd_msgs::InconsistencyArray::MODE_REGIONS : scd_msgs::InconsistencyArray::MODE_OCTREE;
  msg.model_id = info.model_id;
  msg.target_id = info.target_id;
  msg.exceeding_ratio = info.config.exceeding_ratio;
  msg.missing_ratio = info.config.missing_ratio;
  msg.volume_threshold = info.config.volume_threshold_m3;
  msg.algorithm = toString(info.config.algorithm);
  for (const Cluster& c : result.clusters)
  {
    scd_msgs::Inconsistency item;
    item.kind = c.kind == Kind::Exceeding ? scd_msgs::Inconsistency::EXCEEDING : scd_msgs::Inconsistency::MISSING;
    item.center = point(c.center);
    item.volume = c.volume_m3;
    item.min = point(c.min);
    item.max = point(c.max);
    item.cell_count = static_cast<uint32_t>(c.cell_count);
    item.region_id = c.region_id;
    item.region_name = c.region_name;
    msg.inconsistencies.push_back(item);
  }
  return msg;
}

visualization_msgs::MarkerArray makeMarkers(const DetectionResult& result, const CycleInfo& info,
                                            const std::vector<Region>& regions)
{
  visualization_msgs::MarkerArray out;
  auto clear = baseMarker(info, "", 0, visualization_msgs::Marker::CUBE);
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  int cell_id = 0;
  const std::size_t n = result.clusters.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Cluster& cluster = result.clusters[i];
    const double t = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    addClusterCells(cluster, clusterColor(cluster.kind, t), info, &cell_id, &out);
    out.markers.push_back(label(cluster, static_cast<int>(i), info));
  }
  if (info.config.searchable)
    out.markers.push_back(searchableWire(info.config.searchable->box, info));
  for (std::size_t i = 0; i < regions.size(); ++i)
  {
    const BoundingBox& box = regions[i].box;
    const bool free = box.state() == BoxState::Free;
    out.markers.push_back(boxMarker(info, "regions", static_cast<int>(i), box.center(), box.size(),
                                    free ? rgba(0, 0.8, 0, 0.25) : rgba(0.9, 0, 0, 0.25)));
  }
  return out;
}

}  // namespace spatial_change_detection
