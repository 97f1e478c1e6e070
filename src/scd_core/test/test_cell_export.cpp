// Cell export: a real detection written as PLY and PCD, read back with PCL's own readers.
#include <cstdint>
#include <cstring>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "scene.h"
#include "scd_core/cell_export.h"

namespace scd = spatial_change_detection;

namespace
{
constexpr double kRes = 0.1;

/// A box moved along x: one exceeding and one missing cluster of 27 voxels' volume each.
scd::DetectionResult movedBox()
{
  auto model = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 2, 1, 1 });
  auto target = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 2, 1, 1 });
  scd_test::fillBox(model.get(), { 0.2, 0.2, 0.2 }, { 0.5, 0.5, 0.5 }, true);
  scd_test::fillBox(target.get(), { 1.2, 0.2, 0.2 }, { 1.5, 0.5, 0.5 }, true);
  scd_test::finish(model.get());
  scd_test::finish(target.get());
  return scd::detectOctreeChanges(*model, *target, scd::DetectionConfig::spec());
}

std::string tempPath(const std::string& name)
{
  return ::testing::TempDir() + "scd_cell_export_" + name;
}

const pcl::PCLPointField* field(const pcl::PCLPointCloud2& cloud, const std::string& name)
{
  for (const auto& f : cloud.fields)
    if (f.name == name)
      return &f;
  return nullptr;
}

template <typename T>
T valueAt(const pcl::PCLPointCloud2& cloud, std::size_t i, const std::string& name)
{
  T value;
  std::memcpy(&value, &cloud.data[i * cloud.point_step + field(cloud, name)->offset], sizeof(T));
  return value;
}
}  // namespace

TEST(CellExport, PointsCoverEveryClusterWithItsVolume)
{
  const scd::DetectionResult result = movedBox();
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(result.clusters.size(), 2u);
  const auto points = scd::inconsistentCellPoints(result, kRes);
  std::map<std::uint32_t, double> volume;
  for (const scd::CellPoint& p : points)
  {
    const scd::Cluster& c = result.clusters.at(p.cluster);
    EXPECT_EQ(p.kind, c.kind);
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_GT(p.center[a], c.min[a]);
      EXPECT_LT(p.center[a], c.max[a]);
    }
    volume[p.cluster] += p.size_m * p.size_m * p.size_m;
  }
  EXPECT_NEAR(volume[0], result.clusters[0].volume_m3, 1e-9);
  EXPECT_NEAR(volume[1], result.clusters[1].volume_m3, 1e-9);
}

TEST(CellExport, MissingRegionIsOnePointAtItsCentre)
{
  scd::DetectionResult result;
  scd::Cluster region;
  region.kind = scd::Kind::Missing;
  region.center = { 1, 2, 3 };
  region.min = { 0.8, 1.9, 2.7 };
  region.max = { 1.2, 2.1, 3.3 };
  result.clusters.push_back(region);
  const auto points = scd::inconsistentCellPoints(result, kRes);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].center, region.center);
  EXPECT_NEAR(points[0].size_m, 0.6, 1e-12);
}

TEST(CellExport, PclReadsThePcdWithKindColourAndCluster)
{
  const auto points = scd::inconsistentCellPoints(movedBox(), kRes);
  const std::string path = tempPath("cells.pcd");
  std::string error;
  ASSERT_TRUE(scd::writeCellsFile(path, points, "map", &error)) << error;

  pcl::PointCloud<pcl::PointXYZRGB> xyzrgb;
  ASSERT_EQ(pcl::io::loadPCDFile(path, xyzrgb), 0);
  ASSERT_EQ(xyzrgb.size(), points.size());
  pcl::PCLPointCloud2 raw;
  ASSERT_EQ(pcl::io::loadPCDFile(path, raw), 0);
  ASSERT_TRUE(field(raw, "kind") && field(raw, "cluster") && field(raw, "size_m"));
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const bool exceeding = points[i].kind == scd::Kind::Exceeding;
    EXPECT_FLOAT_EQ(xyzrgb[i].x, static_cast<float>(points[i].center[0]));
    EXPECT_FLOAT_EQ(xyzrgb[i].z, static_cast<float>(points[i].center[2]));
    EXPECT_EQ(xyzrgb[i].r, exceeding ? 255 : 0);
    EXPECT_EQ(xyzrgb[i].b, exceeding ? 0 : 255);
    EXPECT_EQ(valueAt<std::uint8_t>(raw, i, "kind"), exceeding ? 0 : 1);
    EXPECT_EQ(valueAt<std::uint32_t>(raw, i, "cluster"), points[i].cluster);
    EXPECT_FLOAT_EQ(valueAt<float>(raw, i, "size_m"), static_cast<float>(points[i].size_m));
  }
}

TEST(CellExport, PclReadsThePly)
{
  const auto points = scd::inconsistentCellPoints(movedBox(), kRes);
  const std::string path = tempPath("cells.ply");
  std::string error;
  ASSERT_TRUE(scd::writeCellsFile(path, points, "world", &error)) << error;
  pcl::PCLPointCloud2 raw;
  ASSERT_EQ(pcl::io::loadPLYFile(path, raw), 0);
  ASSERT_EQ(raw.width * raw.height, points.size());
  ASSERT_TRUE(field(raw, "x") && field(raw, "rgb") && field(raw, "kind") && field(raw, "cluster"));
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    EXPECT_FLOAT_EQ(valueAt<float>(raw, i, "y"), static_cast<float>(points[i].center[1]));
    EXPECT_EQ(valueAt<std::uint32_t>(raw, i, "cluster"), points[i].cluster);
  }
}

TEST(CellExport, RefusesOtherExtensionsAndUnwritablePaths)
{
  std::string error;
  EXPECT_FALSE(scd::writeCellsFile(tempPath("cells.txt"), {}, "world", &error));
  EXPECT_NE(error.find(".ply or .pcd"), std::string::npos);
  EXPECT_FALSE(scd::writeCellsFile("/nonexistent_dir/cells.ply", {}, "world", &error));
  EXPECT_NE(error.find("cannot write"), std::string::npos);
}
