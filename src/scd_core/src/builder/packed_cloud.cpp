#include "scd_core/builder/packed_cloud.h"

#include <cstring>
#include <stdexcept>

namespace spatial_change_detection
{
namespace builder
{
namespace
{
std::uint32_t floatFieldOffset(const PackedCloud& cloud, const std::string& name)
{
  for (const PackedField& f : cloud.fields)
    if (f.name == name)
    {
      if (f.datatype != PackedField::kFloat32)
        throw std::invalid_argument("PointCloud2 field '" + name + "' is not FLOAT32");
      if (std::size_t(f.offset) + 4 > cloud.point_step)
        throw std::invalid_argument("PointCloud2 field '" + name + "' lies outside point_step");
      return f.offset;
    }
  throw std::invalid_argument("PointCloud2 has no field '" + name + "'");
}
}  // namespace

void packedCloudToPoints(const PackedCloud& cloud, const octomath::Pose6D& sensor_to_map, octomap::Pointcloud* out)
{
  const std::uint32_t ox = floatFieldOffset(cloud, "x"), oy = floatFieldOffset(cloud, "y"),
                      oz = floatFieldOffset(cloud, "z");
  // memcpy below reads host-order floats; a big-endian cloud would come out as garbage points.
  if (cloud.is_bigendian)
    throw std::invalid_argument("PointCloud2 is big-endian");
  if (cloud.height > 0 && (std::size_t(cloud.row_step) < std::size_t(cloud.width) * cloud.point_step ||
                           cloud.data_size < std::size_t(cloud.row_step) * cloud.height))
    throw std::invalid_argument("PointCloud2 data is shorter than width x height x point_step");
  out->clear();
  out->reserve(std::size_t(cloud.width) * cloud.height);
  for (std::uint32_t r = 0; r < cloud.height; ++r)
  {
    const std::uint8_t* row = cloud.data + std::size_t(r) * cloud.row_step;
    for (std::uint32_t c = 0; c < cloud.width; ++c)
    {
      const std::uint8_t* p = row + std::size_t(c) * cloud.point_step;
      float x, y, z;
      std::memcpy(&x, p + ox, 4);  // memcpy: fields need not be aligned
      std::memcpy(&y, p + oy, 4);
      std::memcpy(&z, p + oz, 4);
      out->push_back(x, y, z);
    }
  }
  out->transform(sensor_to_map);
}

}  // namespace builder
}  // namespace spatial_change_detection
