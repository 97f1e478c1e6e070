// Inputs of the builder core: depth images, searchable-space files, parameters vs config/builder.yaml.
#include <unistd.h>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scd_core/builder/builder_params.h"
#include "scd_core/builder/depth_to_points.h"
#include "scd_core/octree_io.h"
#include "scd_core/builder/searchable_space.h"

namespace sb = spatial_change_detection::builder;

namespace
{
sb::PinholeIntrinsics qvga()
{
  sb::PinholeIntrinsics k;
  k.width = 320;
  k.height = 240;
  k.fx = k.fy = 285.;
  k.cx = 159.5;
  k.cy = 119.5;
  return k;
}

std::string writeTemp(const std::string& name, const std::string& text)
{
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(DepthToPoints, FlatImageGivesPinholeRaysAndSkipsZeros)
{
  const sb::PinholeIntrinsics k = qvga();
  std::vector<std::uint16_t> img(k.width * k.height, 1500);
  img[0] = 0;  // no return
  octomap::Pointcloud pc;
  sb::depthMmToPoints(img.data(), k.width * 2, k, 1, &pc);
  ASSERT_EQ(pc.size(), img.size() - 1);
  const octomap::point3d& p = pc[0];  // pixel (1, 0)
  EXPECT_FLOAT_EQ(p.z(), 1.5f);
  EXPECT_NEAR(p.x(), (1 - k.cx) / k.fx * 1.5, 1e-5);
  EXPECT_NEAR(p.y(), (0 - k.cy) / k.fy * 1.5, 1e-5);
  sb::depthMmToPoints(img.data(), k.width * 2, k, 4, &pc);
  EXPECT_EQ(pc.size(), std::size_t(80 * 60 - 1));
}

TEST(DepthToPoints, FloatDepthSkipsNanAndRejectsBadIntrinsics)
{
  sb::PinholeIntrinsics k = qvga();
  std::vector<float> img(k.width * k.height, 2.f);
  img[5] = std::numeric_limits<float>::quiet_NaN();
  img[6] = -1.f;
  octomap::Pointcloud pc;
  sb::depthMToPoints(img.data(), k.width * 4, k, 1, &pc);
  EXPECT_EQ(pc.size(), img.size() - 2);
  EXPECT_THROW(sb::depthMToPoints(img.data(), k.width * 2, k, 1, &pc), std::invalid_argument) << "short step";
  k.fx = 0.;
  EXPECT_THROW(sb::depthMToPoints(img.data(), k.width * 4, k, 1, &pc), std::invalid_argument) << "K all zero";
}

TEST(SearchableSpace, LoadsTheSharedFormatAndRejectsBadBoxes)
{
  const sb::AxisBox box = sb::loadSearchableCropBox(
      writeTemp("ss_ok.yaml", "frame_id: world\nmin: [0, -1, 0.1]\nmax: [2, 1, 1.5]\n"), "world");
  EXPECT_FLOAT_EQ(box.min.y(), -1.f);
  EXPECT_FLOAT_EQ(box.max.z(), 1.5f);
  // No frame_id: the map's frame, as the detector takes it.
  EXPECT_FLOAT_EQ(sb::loadSearchableCropBox(writeTemp("ss_noframe.yaml", "min: [0, 0, 0]\nmax: [1, 1, 1]\n"), "map")
                      .max.x(),
                  1.f);
  EXPECT_THROW(sb::loadSearchableCropBox(writeTemp("ss_other.yaml", "frame_id: map\nmin: [0, 0, 0]\nmax: [1, 1, 1]\n"),
                                         "world"),
               std::invalid_argument);
  EXPECT_THROW(sb::loadSearchableCropBox(writeTemp("ss_bad.yaml", "min: [0, 0, 0]\nmax: [1, -1, 1]\n"), "world"),
               std::invalid_argument);
  EXPECT_THROW(sb::loadSearchableCropBox(writeTemp("ss_short.yaml", "min: [0, 0]\nmax: [1, 1, 1]\n"), "world"),
               std::invalid_argument);
  EXPECT_THROW(sb::loadSearchableCropBox("/nonexistent/ss.yaml", "world"), std::invalid_argument);
}

TEST(BuilderParams, ConfigFileListsExactlyTheParametersTheNodeReads)
{
  sb::YamlParamSource src(std::string(SCD_CONFIG_DIR) + "/builder.yaml");
  const sb::BuilderNodeConfig c = sb::readBuilderNodeConfig(src);
  EXPECT_EQ(src.presentNames(), src.askedNames()) << "config/builder.yaml and readBuilderNodeConfig disagree";
  const sb::BuilderNodeConfig defaults;
  EXPECT_EQ(c.frame_id, defaults.frame_id);
  EXPECT_DOUBLE_EQ(c.integrator.resolution_m, defaults.integrator.resolution_m);
  EXPECT_DOUBLE_EQ(c.integrator.sensor_model.prob_hit, defaults.integrator.sensor_model.prob_hit);
  EXPECT_DOUBLE_EQ(c.integrator.carve_stop_before_endpoint_m, sb::kDefaultCarveStopM);
  EXPECT_FALSE(c.integrator.crop.has_value());
}

TEST(BuilderParams, SearchableSpaceFileBecomesTheCropBoxAndFramesMustMatch)
{
  const std::string yaml = writeTemp("params.yaml", "searchable_space_file: " +
                                                        writeTemp("ss.yaml", "frame_id: world\nmin: [0, 0, 0]\n"
                                                                             "max: [1, 2, 3]\n") +
                                                        "\n");
  sb::YamlParamSource src(yaml);
  const sb::BuilderNodeConfig c = sb::readBuilderNodeConfig(src);
  ASSERT_TRUE(c.integrator.crop.has_value());
  EXPECT_FLOAT_EQ(c.integrator.crop->max.z(), float(3.0 + sb::kDefaultCropMarginM));
  EXPECT_FLOAT_EQ(c.integrator.crop->min.x(), float(-sb::kDefaultCropMarginM));
  sb::YamlParamSource other(writeTemp("params_map.yaml", "frame_id: map\nsearchable_space_file: " +
                                                    writeTemp("ss2.yaml", "frame_id: world\nmin: [0, 0, 0]\n"
                                                                          "max: [1, 2, 3]\n") +
                                                    "\n"));
  EXPECT_THROW(sb::readBuilderNodeConfig(other), std::invalid_argument);
  sb::YamlParamSource half(writeTemp("params_half.yaml", "searchable_space:\n  min: [0, 0, 0]\n  max: []\n"));
  EXPECT_THROW(sb::readBuilderNodeConfig(half), std::invalid_argument);
}

TEST(BuilderParams, CropMarginGrowsTheSearchableBoxOnEverySideAndMustNotBeNegative)
{
  const std::string box = "searchable_space:\n  min: [0, 0, 0]\n  max: [1, 2, 3]\n";
  sb::YamlParamSource exact(writeTemp("params_m0.yaml", box + "crop_margin_m: 0\n"));
  const sb::BuilderNodeConfig at_box = sb::readBuilderNodeConfig(exact);
  ASSERT_TRUE(at_box.integrator.crop.has_value());
  EXPECT_FLOAT_EQ(at_box.integrator.crop->max.y(), 2.f);
  sb::YamlParamSource wide(writeTemp("params_m25.yaml", box + "crop_margin_m: 0.25\n"));
  const sb::BuilderNodeConfig grown = sb::readBuilderNodeConfig(wide);
  EXPECT_FLOAT_EQ(grown.integrator.crop->min.z(), -0.25f);
  EXPECT_FLOAT_EQ(grown.integrator.crop->max.x(), 1.25f);
  sb::YamlParamSource negative(writeTemp("params_neg.yaml", box + "crop_margin_m: -0.1\n"));
  EXPECT_THROW(sb::readBuilderNodeConfig(negative), std::invalid_argument);
}

TEST(OctreeFile, SavesByExtensionAndRejectsOthers)
{
  octomap::OcTree tree(0.1);
  tree.updateNode(octomap::point3d(1, 2, 3), true);
  const std::string bt = testing::TempDir() + "t.bt", ot = testing::TempDir() + "t.ot";
  ASSERT_TRUE(spatial_change_detection::writeOcTreeFile(tree, bt));
  ASSERT_TRUE(spatial_change_detection::writeOcTreeFile(tree, ot));
  // Written beside the target and renamed: nothing temporary is left behind.
  EXPECT_FALSE(std::ifstream(bt + ".tmp." + std::to_string(::getpid())).good());
  octomap::OcTree back(0.1);
  ASSERT_TRUE(back.readBinary(bt));
  EXPECT_TRUE(back.isNodeOccupied(back.search(1, 2, 3)));
  std::unique_ptr<octomap::AbstractOcTree> full(octomap::AbstractOcTree::read(ot));
  ASSERT_NE(full, nullptr);
  EXPECT_EQ(full->getTreeType(), "OcTree");
  std::string error;
  EXPECT_FALSE(spatial_change_detection::writeOcTreeFile(tree, testing::TempDir() + "t.pcd", &error));
  EXPECT_NE(error.find(".bt"), std::string::npos);
  EXPECT_FALSE(spatial_change_detection::writeOcTreeFile(tree, "/nonexistent/dir/t.bt", &error));
}

TEST(BuilderParams, IntegrationSchemeIsRayCastUnlessProjectiveIsAsked)
{
  sb::YamlParamSource none(writeTemp("scheme_none.yaml", "frame_id: map\n"));
  EXPECT_EQ(sb::readBuilderNodeConfig(none).integrator.scheme, sb::IntegrationScheme::kRayCast);
  sb::YamlParamSource projective(writeTemp("scheme_projective.yaml", "integration_scheme: projective\n"));
  EXPECT_EQ(sb::readBuilderNodeConfig(projective).integrator.scheme, sb::IntegrationScheme::kProjective);
  sb::YamlParamSource bad(writeTemp("scheme_bad.yaml", "integration_scheme: voxblox\n"));
  EXPECT_THROW(sb::readBuilderNodeConfig(bad), std::invalid_argument);
}
