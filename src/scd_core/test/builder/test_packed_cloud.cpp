// The PointCloud2-layout reader shared by octree_builder_node and the build_octree CLI: field
// offsets, row padding, the transform, and every malformed layout refused with a reason.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scd_core/builder/packed_cloud.h"

using spatial_change_detection::builder::PackedCloud;
using spatial_change_detection::builder::PackedField;
using spatial_change_detection::builder::packedCloudToPoints;

namespace
{
constexpr std::uint8_t kUint8 = 2;  // PointField::UINT8

/** XYZ + 1 rgb byte + padding: point_step 16, x at 1 (unaligned), rows padded by 8 bytes. */
struct Layout
{
  std::vector<std::uint8_t> bytes;
  PackedCloud cloud;

  Layout(std::uint32_t width, std::uint32_t height)
  {
    cloud.fields = { { "rgb", 0, kUint8 }, { "x", 1, PackedField::kFloat32 }, { "y", 5, PackedField::kFloat32 },
                     { "z", 9, PackedField::kFloat32 } };
    cloud.width = width;
    cloud.height = height;
    cloud.point_step = 16;
    cloud.row_step = width * 16 + 8;
    bytes.assign(std::size_t(cloud.row_step) * height, 0xAB);
    refresh();
  }
  void refresh()
  {
    cloud.data = bytes.data();
    cloud.data_size = bytes.size();
  }
  void set(std::uint32_t row, std::uint32_t col, float x, float y, float z)
  {
    std::uint8_t* p = bytes.data() + std::size_t(row) * cloud.row_step + std::size_t(col) * cloud.point_step;
    std::memcpy(p + 1, &x, 4);
    std::memcpy(p + 5, &y, 4);
    std::memcpy(p + 9, &z, 4);
  }
};

std::string errorOf(const PackedCloud& cloud)
{
  octomap::Pointcloud out;
  try
  {
    packedCloudToPoints(cloud, octomath::Pose6D(), &out);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PackedCloud, ReadsUnalignedFieldsAcrossPaddedRowsInOrder)
{
  Layout l(2, 2);
  l.set(0, 0, 1.f, 2.f, 3.f);
  l.set(0, 1, 4.f, 5.f, 6.f);
  l.set(1, 0, 7.f, 8.f, 9.f);
  l.set(1, 1, std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f);
  octomap::Pointcloud out;
  out.push_back(99.f, 99.f, 99.f);  // replaced, not appended to
  packedCloudToPoints(l.cloud, octomath::Pose6D(), &out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_FLOAT_EQ(out[0].x(), 1.f);
  EXPECT_FLOAT_EQ(out[1].z(), 6.f);
  EXPECT_FLOAT_EQ(out[2].y(), 8.f);
  EXPECT_TRUE(std::isnan(out[3].x()));  // kept: the integrator skips it
}

TEST(PackedCloud, AppliesTheSensorToMapTransform)
{
  Layout l(1, 1);
  l.set(0, 0, 1.f, 0.f, 0.f);
  // Translation (0, 0, 2) and 90 degrees about z: x -> y.
  const octomath::Pose6D pose(octomath::Vector3(0.f, 0.f, 2.f),
                              octomath::Quaternion(std::sqrt(0.5), 0., 0., std::sqrt(0.5)));
  octomap::Pointcloud out;
  packedCloudToPoints(l.cloud, pose, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].x(), 0.f, 1e-6);
  EXPECT_NEAR(out[0].y(), 1.f, 1e-6);
  EXPECT_NEAR(out[0].z(), 2.f, 1e-6);
}

TEST(PackedCloud, EmptyCloudGivesNoPoints)
{
  Layout l(0, 0);
  octomap::Pointcloud out;
  packedCloudToPoints(l.cloud, octomath::Pose6D(), &out);
  EXPECT_EQ(out.size(), 0u);
}

TEST(PackedCloud, RefusesMalformedLayoutsWithTheReason)
{
  Layout missing(1, 1);
  missing.cloud.fields.pop_back();
  EXPECT_EQ(errorOf(missing.cloud), "PointCloud2 has no field 'z'");

  Layout not_float(1, 1);
  not_float.cloud.fields[1].datatype = kUint8;
  EXPECT_EQ(errorOf(not_float.cloud), "PointCloud2 field 'x' is not FLOAT32");

  Layout outside(1, 1);
  outside.cloud.fields[3].offset = 13;  // 13 + 4 > point_step 16
  EXPECT_EQ(errorOf(outside.cloud), "PointCloud2 field 'z' lies outside point_step");

  Layout short_data(2, 2);
  short_data.bytes.pop_back();
  short_data.refresh();
  EXPECT_EQ(errorOf(short_data.cloud), "PointCloud2 data is shorter than width x height x point_step");

  Layout short_rows(2, 1);
  short_rows.cloud.row_step = 31;  // < width x point_step
  EXPECT_EQ(errorOf(short_rows.cloud), "PointCloud2 data is shorter than width x height x point_step");

  Layout big_endian(1, 1);
  big_endian.cloud.is_bigendian = true;
  EXPECT_EQ(errorOf(big_endian.cloud), "PointCloud2 is big-endian");
}
