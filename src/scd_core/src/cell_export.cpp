#include "scd_core/cell_export.h"

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace spatial_change_detection
{
namespace
{
bool endsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// %.9g round-trips a float32, which is what both formats declare.
std::string number(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.9g", static_cast<double>(static_cast<float>(value)));
  return buffer;
}

std::string xyz(const CellPoint& p)
{
  return number(p.center[0]) + " " + number(p.center[1]) + " " + number(p.center[2]);
}
}  // namespace

std::vector<CellPoint> inconsistentCellPoints(const DetectionResult& result, double resolution_m)
{
  std::vector<CellPoint> points;
  for (std::size_t i = 0; i < result.clusters.size(); ++i)
  {
    const Cluster& cluster = result.clusters[i];
    CellPoint p;
    p.kind = cluster.kind;
    p.cluster = static_cast<std::uint32_t>(i);
    if (cluster.cells.empty())
    {
      p.center = cluster.center;
      for (int a = 0; a < 3; ++a)
        p.size_m = std::max(p.size_m, cluster.max[a] - cluster.min[a]);
      points.push_back(p);
      continue;
    }
    for (const Cell& cell : cluster.cells)
    {
      p.center = cell.box(resolution_m).center();
      p.size_m = cell.size(resolution_m);
      points.push_back(p);
    }
  }
  return points;
}

std::uint32_t kindRgb(Kind kind)
{
  return kind == Kind::Exceeding ? 0xFF0000u : 0x0000FFu;
}

void writeCellsPly(const std::vector<CellPoint>& points, const std::string& frame_id, std::ostream& out)
{
  out << "ply\nformat ascii 1.0\n"
      << "comment spatial_change_detection inconsistent cells; frame_id " << frame_id << "\n"
      << "comment kind 0 exceeding, 1 missing; cluster = index in the detect JSON clusters\n"
      << "element vertex " << points.size() << "\n"
      << "property float x\nproperty float y\nproperty float z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "property uchar kind\nproperty uint cluster\nproperty float size_m\nend_header\n";
  for (const CellPoint& p : points)
  {
    const std::uint32_t rgb = kindRgb(p.kind);
    out << xyz(p) << " " << ((rgb >> 16) & 0xFF) << " " << ((rgb >> 8) & 0xFF) << " " << (rgb & 0xFF) << " "
        << int(kindCode(p.kind)) << " " << p.cluster << " " << number(p.size_m) << "\n";
  }
}

void writeCellsPcd(const std::vector<CellPoint>& points, const std::string& frame_id, std::ostream& out)
{
  // rgb as U4: PCL reads it into PointXYZRGB either way, and an integer survives ASCII exactly.
  out << "# .PCD v0.7 - Point Cloud Data file format\n"
      << "# spatial_change_detection inconsistent cells; frame_id " << frame_id << "\n"
      << "# kind 0 exceeding, 1 missing; cluster = index in the detect JSON clusters\n"
      << "VERSION 0.7\nFIELDS x y z rgb kind cluster size_m\nSIZE 4 4 4 4 1 4 4\nTYPE F F F U U U F\n"
      << "COUNT 1 1 1 1 1 1 1\nWIDTH " << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS "
      << points.size() << "\nDATA ascii\n";
  for (const CellPoint& p : points)
    out << xyz(p) << " " << kindRgb(p.kind) << " " << int(kindCode(p.kind)) << " " << p.cluster << " "
        << number(p.size_m) << "\n";
}

bool isCellExportPath(const std::string& path)
{
  return endsWith(path, ".ply") || endsWith(path, ".pcd");
}

bool writeCellsFile(const std::string& path, const std::vector<CellPoint>& points, const std::string& frame_id,
                    std::string* error)
{
  if (!isCellExportPath(path))
  {
    *error = "export file '" + path + "' must end in .ply or .pcd";
    return false;
  }
  std::ofstream out(path, std::ios::trunc);
  if (endsWith(path, ".ply"))
    writeCellsPly(points, frame_id, out);
  else
    writeCellsPcd(points, frame_id, out);
  out.close();
  if (out.fail())
  {
    *error = "cannot write export file '" + path + "'";
    return false;
  }
  return true;
}

}  // namespace spatial_change_detection
