// The firm-free test inside the comparison (detectOctreeChanges, either tree type): an exceeding
// cluster where the model's free space was only grazed (one miss) is dropped, one where the model
// looked (clamped free) is kept, and the fixed-camera profile and SPEC keep both.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <octomap/OcTree.h>

#include "scene.h"
#include "scd_core/compact_octree.h"
#include "scd_core/detection.h"

namespace scd = spatial_change_detection;

namespace
{
constexpr double kRes = 0.05;
const scd::Vec3 kWeakMin{ 1.0, 0.0, 0.0 };  // the model's free space only grazed beyond x = 1 m
const scd::Vec3 kRoomMax{ 2.0, 1.0, 1.0 };

struct Pair
{
  std::unique_ptr<octomap::OcTree> model, target;
};

/// Model: free room, clamped over x < 1 m, one miss (p 0.4) beyond. Target: the same room with a
/// 15 cm box in each half.
Pair grazedPair()
{
  Pair p;
  p.model = scd_test::freeSpace(kRes, { 0, 0, 0 }, kRoomMax);
  const float one_miss = octomap::logodds(0.4);
  for (double x = kWeakMin[0] + kRes / 2; x < kRoomMax[0]; x += kRes)
    for (double y = kRes / 2; y < kRoomMax[1]; y += kRes)
      for (double z = kRes / 2; z < kRoomMax[2]; z += kRes)
        p.model->setNodeValue(x, y, z, one_miss, true);
  p.target = scd_test::freeSpace(kRes, { 0, 0, 0 }, kRoomMax);
  scd_test::fillBox(p.target.get(), { 0.4, 0.4, 0.4 }, { 0.55, 0.55, 0.55 }, true);  // firm half
  scd_test::fillBox(p.target.get(), { 1.4, 0.4, 0.4 }, { 1.55, 0.55, 0.55 }, true);  // grazed half
  scd_test::finish(p.model.get());
  scd_test::finish(p.target.get());
  return p;
}

int exceedingCount(const scd::DetectionResult& result)
{
  EXPECT_TRUE(result.ok()) << result.error;
  int n = 0;
  for (const scd::Cluster& c : result.clusters)
    n += c.kind == scd::Kind::Exceeding;
  return n;
}
}  // namespace

TEST(FirmFree, TheComparisonDropsTheExceedingClusterTheModelOnlyGrazed)
{
  const Pair p = grazedPair();
  scd::DetectionConfig config;  // robot profile: the test is on
  const scd::DetectionResult result = scd::detectOctreeChanges(*p.model, *p.target, config);
  ASSERT_EQ(exceedingCount(result), 1);
  EXPECT_LT(result.clusters[0].center[0], 1.0);  // the box where the model looked
  // Compact trees (the detect CLI's default) drop the same one.
  EXPECT_EQ(exceedingCount(scd::detectOctreeChanges(scd::CompactOcTree(*p.model), scd::CompactOcTree(*p.target),
                                                    config)),
            1);
}

TEST(FirmFree, FixedCameraSpecAndFractionZeroKeepBoth)
{
  const Pair p = grazedPair();
  scd::DetectionConfig fixed;
  ASSERT_TRUE(scd::DetectionConfig::profile("fixed-camera", &fixed));
  fixed.tolerance_m = scd::DetectionConfig().tolerance_m;  // only the firm-free test differs
  EXPECT_EQ(exceedingCount(scd::detectOctreeChanges(*p.model, *p.target, fixed)), 2);
  scd::DetectionConfig off;
  off.exceeding_firm_free_min_fraction = 0.0;
  EXPECT_EQ(exceedingCount(scd::detectOctreeChanges(*p.model, *p.target, off)), 2);
  EXPECT_EQ(scd::DetectionConfig::spec().exceeding_firm_free_min_fraction, 0.0);
}

TEST(FirmFree, OutOfRangeSettingsAreRefused)
{
  scd::DetectionConfig c;
  c.exceeding_firm_free_min_fraction = 1.5;
  EXPECT_NE(c.validate().find("exceeding_firm_free_min_fraction"), std::string::npos);
  c = scd::DetectionConfig();
  c.model_firm_free_max_probability = 0.5;
  EXPECT_NE(c.validate().find("model_firm_free_max_probability"), std::string::npos);
  c.model_firm_free_max_probability = std::nan("");
  EXPECT_NE(c.validate().find("model_firm_free_max_probability"), std::string::npos);
}
