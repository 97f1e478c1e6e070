/**
 * @file packed_cloud.h
 * @brief Points out of a packed point buffer laid out as sensor_msgs/PointCloud2 (or
 *        pcl::PCLPointCloud2) lays them out, without including either: the node and the bag CLI
 *        share this one reader. ROS-free.
 */
#ifndef SCD_CORE_BUILDER_PACKED_CLOUD_H
#define SCD_CORE_BUILDER_PACKED_CLOUD_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <octomap/Pointcloud.h>
#include <octomap/math/Pose6D.h>

namespace spatial_change_detection
{
namespace builder
{
/** One field of a point (PointField: name, byte offset, datatype code). */
struct PackedField
{
  static constexpr std::uint8_t kFloat32 = 7;  ///< PointField::FLOAT32
  std::string name;
  std::uint32_t offset = 0;  ///< [bytes] from the start of a point
  std::uint8_t datatype = 0;
};

/** A non-owning view of a packed cloud; data must outlive it. */
struct PackedCloud
{
  std::vector<PackedField> fields;
  std::uint32_t width = 0, height = 0;          ///< [points]
  std::uint32_t point_step = 0, row_step = 0;   ///< [bytes]
  bool is_bigendian = false;
  const std::uint8_t* data = nullptr;
  std::size_t data_size = 0;  ///< [bytes]
};

/**
 * Copies the x, y, z fields of every point (organised or not, any other fields) into out,
 * transformed by sensor_to_map; NaN points are kept (the integrator skips them).
 * @throws std::invalid_argument if x, y or z is missing, not FLOAT32 or outside point_step, the
 *         data is big-endian, or the data is shorter than height x row_step.
 */
void packedCloudToPoints(const PackedCloud& cloud, const octomath::Pose6D& sensor_to_map, octomap::Pointcloud* out);

/** The view of any message shaped as PointCloud2 (fields, width, height, ..., data). */
template <class CloudMsg>
PackedCloud packedCloudOf(const CloudMsg& msg)
{
  PackedCloud c;
  for (const auto& f : msg.fields)
    c.fields.push_back(PackedField{ f.name, f.offset, f.datatype });
  c.width = msg.width;
  c.height = msg.height;
  c.point_step = msg.point_step;
  c.row_step = msg.row_step;
  c.is_bigendian = msg.is_bigendian;
  c.data = msg.data.data();
  c.data_size = msg.data.size();
  return c;
}

/** An OctoMap pose from any transform shaped as geometry_msgs/Transform (translation [m], rotation). */
template <class TransformMsg>
octomath::Pose6D poseOf(const TransformMsg& t)
{
  return octomath::Pose6D(octomath::Vector3(t.translation.x, t.translation.y, t.translation.z),
                          octomath::Quaternion(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z));
}

}  // namespace builder
}  // namespace spatial_change_detection

#endif  // SCD_CORE_BUILDER_PACKED_CLOUD_H
