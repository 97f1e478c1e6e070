/**
 * @file cell_export.h
 * @brief A detection's inconsistent cells as points, written as ASCII PLY or PCD for point cloud
 *        viewers (pcl_viewer, CloudCompare, MeshLab). ROS-free; the node publishes the same points
 *        as a PointCloud2.
 */
#ifndef SCD_CORE_CELL_EXPORT_H
#define SCD_CORE_CELL_EXPORT_H

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "scd_core/detection.h"

namespace spatial_change_detection
{
/// One inconsistent cell.
struct CellPoint
{
  Vec3 center{ { 0, 0, 0 } };  ///< cell centre [m]
  double size_m = 0.0;         ///< cell edge length [m]
  Kind kind = Kind::Exceeding;
  std::uint32_t cluster = 0;  ///< index of its cluster in DetectionResult::clusters (and the JSON)
};

/**
 * Every cell of every cluster, in cluster order. A missing region (a cluster without cells) gives
 * one point at its centre, sized by its largest side, so it still shows in a viewer.
 * @param resolution_m leaf size of the compared trees [m]
 */
std::vector<CellPoint> inconsistentCellPoints(const DetectionResult& result, double resolution_m);

/// Colour of a kind as packed 0x00RRGGBB (PCL's rgb layout): red exceeding, blue missing.
std::uint32_t kindRgb(Kind kind);
/// The kind field of the exports: 0 exceeding, 1 missing (Kind's values, Inconsistency.msg's).
inline std::uint8_t kindCode(Kind kind)
{
  return static_cast<std::uint8_t>(kind);
}

/**
 * ASCII PLY: vertex properties x y z (float), red green blue (uchar), kind (uchar, 0 exceeding,
 * 1 missing), cluster (uint), size_m (float); the frame in a comment line.
 */
void writeCellsPly(const std::vector<CellPoint>& points, const std::string& frame_id, std::ostream& out);

/**
 * ASCII PCD v0.7: fields x y z (F4), rgb (U4, packed 0x00RRGGBB), kind (U1), cluster (U4),
 * size_m (F4); the frame in a comment line.
 */
void writeCellsPcd(const std::vector<CellPoint>& points, const std::string& frame_id, std::ostream& out);

/// @return true if path ends in .ply or .pcd (the formats writeCellsFile knows).
bool isCellExportPath(const std::string& path);

/**
 * Writes PLY or PCD, chosen by the extension.
 * @return false (and *error) for another extension or if the file cannot be written.
 */
bool writeCellsFile(const std::string& path, const std::vector<CellPoint>& points, const std::string& frame_id,
                    std::string* error);

}  // namespace spatial_change_detection

#endif  // SCD_CORE_CELL_EXPORT_H
