// Target-to-model registration (registration.h) and the extent centre of a cluster
// (DetectionConfig::extent_center), for both implementations.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "scene.h"
#include "scd_core/detection.h"
#include "scd_core/registration.h"

namespace scd = spatial_change_detection;
using scd_test::fillBox;
using scd_test::finish;
using scd_test::freeSpace;

namespace
{
constexpr double kRes = 0.1;

/// A corner of a room (floor, two walls) and two blocks, everything moved by `shift` [m]:
/// voxels are set where their centres fall, so a sub-voxel shift moves part of each surface.
std::unique_ptr<octomap::OcTree> room(const scd::Vec3& shift)
{
  auto tree = freeSpace(kRes, { 0, 0, 0 }, { 3, 3, 2 });
  auto box = [&](scd::Vec3 lo, scd::Vec3 hi) {
    for (int i = 0; i < 3; ++i)
    {
      lo[i] += shift[i];
      hi[i] += shift[i];
    }
    fillBox(tree.get(), lo, hi, true);
  };
  box({ 0.2, 0.2, 0.2 }, { 2.8, 2.8, 0.3 });  // floor
  box({ 0.2, 0.2, 0.3 }, { 0.3, 2.8, 1.8 });  // wall x
  box({ 0.3, 0.2, 0.3 }, { 2.8, 0.3, 1.8 });  // wall y
  box({ 1.0, 1.2, 0.3 }, { 1.4, 1.5, 0.9 });
  box({ 2.0, 0.6, 0.3 }, { 2.3, 1.4, 0.6 });
  finish(tree.get());
  return tree;
}

scd::DetectionConfig specWith(scd::Algorithm algorithm)
{
  scd::DetectionConfig c = scd::DetectionConfig::spec();
  c.algorithm = algorithm;
  c.volume_threshold_m3 = 0.0;
  return c;
}

class RegistrationAndCentre : public ::testing::TestWithParam<scd::Algorithm>
{
};
}  // namespace

TEST(Registration, UndoesAShiftOnEveryAxis)
{
  // Surfaces one voxel thick move by whole voxels: (0.1, -0.1, 0.1) [m].
  const auto model = room({ 0, 0, 0 }), target = room({ 0.1, -0.1, 0.1 });
  const scd::Registration g = scd::estimateRegistration(*model, *target, nullptr, {}, 0.5);
  ASSERT_TRUE(g.applied) << g.note;
  EXPECT_NEAR(g.target_to_model.translation[0], -0.1, 0.01);
  EXPECT_NEAR(g.target_to_model.translation[1], 0.1, 0.01);
  EXPECT_NEAR(g.target_to_model.translation[2], -0.1, 0.01);
  for (double angle : g.target_to_model.rpy())
    EXPECT_NEAR(angle, 0.0, 0.01);
  EXPECT_LT(g.rms_after_m, g.rms_before_m);
}

TEST(Registration, IdenticalTreesNeedNoRegistration)
{
  const auto model = room({ 0, 0, 0 }), target = room({ 0, 0, 0 });
  const scd::Registration g = scd::estimateRegistration(*model, *target, nullptr, {}, 0.5);
  EXPECT_FALSE(g.applied);
  EXPECT_EQ(g.note, "negligible offset");
}

TEST(Registration, AnEstimateBeyondTheMaximumShiftIsNotApplied)
{
  const auto model = room({ 0, 0, 0 }), target = room({ 0.1, 0, 0 });
  const scd::Registration g = scd::estimateRegistration(*model, *target, nullptr, {}, 0.02);
  EXPECT_FALSE(g.applied);
  EXPECT_NE(g.note.find("registration_max_shift_m"), std::string::npos);
  EXPECT_EQ(g.target_to_model.translation, (scd::Vec3{ 0, 0, 0 }));
}

TEST(Registration, ResamplingMovesTheTreeByTheTransform)
{
  const auto tree = room({ 0, 0, 0 });
  scd::RigidTransform t;
  t.translation = { 0.2, 0, 0 };
  const auto moved = scd::resampleTree(*tree, t, scd::BoundingBox::fromMinMax({ 0, 0, 0 }, { 3.4, 3, 2 }));
  const octomap::OcTreeNode* wall = moved->search(0.45, 1.0, 1.0);  // the x wall, was at 0.25
  ASSERT_NE(wall, nullptr);
  EXPECT_TRUE(moved->isNodeOccupied(wall));
  const octomap::OcTreeNode* old_wall = moved->search(0.25, 1.0, 1.0);
  ASSERT_NE(old_wall, nullptr);  // maps back to x = 0.05: free in the original
  EXPECT_FALSE(moved->isNodeOccupied(old_wall));
  EXPECT_EQ(moved->search(3.25, 1.0, 1.0), nullptr);  // maps back outside the original: unknown
}

TEST_P(RegistrationAndCentre, RegistrationRemovesTheSurfaceLayersOfAWholeVoxelShift)
{
  const auto model = room({ 0, 0, 0 }), target = room({ 0.1, 0, 0 });
  scd::DetectionConfig c = specWith(GetParam());
  const auto without = scd::detectOctreeChanges(*model, *target, c);
  ASSERT_TRUE(without.ok()) << without.error;
  EXPECT_FALSE(without.clusters.empty());  // SPEC: the shifted wall and block faces flip
  c.registration_max_shift_m = 0.2;
  const auto with = scd::detectOctreeChanges(*model, *target, c);
  ASSERT_TRUE(with.ok()) << with.error;
  EXPECT_TRUE(with.registration.applied) << with.registration.note;
  EXPECT_NEAR(with.registration.target_to_model.translation[0], -0.1, 0.01);
  EXPECT_TRUE(with.clusters.empty()) << with.clusters.size() << " clusters left";
}

TEST_P(RegistrationAndCentre, ExtentCentreOfABoxSeenFromTheFrontAndTopSitsOnItsSupport)
{
  // A shelf (z 0.4-0.5) in both trees; in the target a 0.6 x 0.4 x 0.3 box stands on it, seen
  // only on its front (-y) face and top, as a camera sees it: its inside stays unknown.
  auto model = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 }), target = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  for (auto* tree : { model.get(), target.get() })
    fillBox(tree, { 0.2, 0.2, 0.4 }, { 1.8, 1.8, 0.5 }, true);
  for (double x = 0.65; x < 1.2; x += kRes)
    for (double y = 0.85; y < 1.2; y += kRes)
      for (double z = 0.55; z < 0.7; z += kRes)
        target->deleteNode(x, y, z);  // the inside: unknown
  fillBox(target.get(), { 0.6, 0.8, 0.5 }, { 1.2, 0.9, 0.8 }, true);  // front face
  fillBox(target.get(), { 0.6, 0.8, 0.7 }, { 1.2, 1.2, 0.8 }, true);  // top face
  finish(model.get());
  finish(target.get());
  scd::DetectionConfig c = specWith(GetParam());
  const auto cells = scd::detectOctreeChanges(*model, *target, c);
  c.extent_center = true;
  const auto extent = scd::detectOctreeChanges(*model, *target, c);
  ASSERT_EQ(cells.clusters.size(), 1u);
  ASSERT_EQ(extent.clusters.size(), 1u);
  // The box occupies x 0.6-1.2, y 0.8-1.2, z 0.5-0.8: centre (0.9, 1.0, 0.65). Its extent estimate
  // runs from the support voxel's centre (0.45) to the top voxel's (0.75): z 0.6, half a voxel low.
  const scd::Vec3 truth{ 0.9, 1.0, 0.65 };
  EXPECT_NEAR(extent.clusters[0].center[0], truth[0], 1e-9);
  EXPECT_NEAR(extent.clusters[0].center[1], truth[1], 1e-9);
  EXPECT_NEAR(extent.clusters[0].center[2], 0.6, 1e-9);
  // The cell mean sits on the front and top faces, more than half a voxel off.
  const scd::Vec3& mean = cells.clusters[0].center;
  EXPECT_GT(std::hypot(mean[1] - truth[1], mean[2] - truth[2]), 0.5 * kRes);
  // The bounds stay the cells' bounds.
  EXPECT_EQ(extent.clusters[0].min, cells.clusters[0].min);
  EXPECT_EQ(extent.clusters[0].max, cells.clusters[0].max);
}

TEST_P(RegistrationAndCentre, ExtentCentreOfAFloatingClusterIsTheMiddleOfItsBounds)
{
  auto model = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 }), target = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  fillBox(target.get(), { 0.5, 0.5, 1.0 }, { 0.8, 0.6, 1.2 }, true);
  fillBox(target.get(), { 0.5, 0.6, 1.1 }, { 0.6, 0.9, 1.2 }, true);  // an L: cell mean != middle
  finish(model.get());
  finish(target.get());
  scd::DetectionConfig c = specWith(GetParam());
  c.extent_center = true;
  const auto result = scd::detectOctreeChanges(*model, *target, c);
  ASSERT_EQ(result.clusters.size(), 1u);
  const scd::Cluster& cluster = result.clusters[0];
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(cluster.center[i], 0.5 * (cluster.min[i] + cluster.max[i]), 1e-9) << "axis " << i;
}

TEST_P(RegistrationAndCentre, ExtentCentreOfAMissingBoxUsesTheModelAboveTheTargetsShelf)
{
  auto model = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 }), target = freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  for (auto* tree : { model.get(), target.get() })
    fillBox(tree, { 0.2, 0.2, 0.4 }, { 1.8, 1.8, 0.5 }, true);
  fillBox(model.get(), { 0.6, 0.8, 0.5 }, { 1.2, 1.2, 0.8 }, true);  // the box, then taken away
  finish(model.get());
  finish(target.get());
  scd::DetectionConfig c = specWith(GetParam());
  c.extent_center = true;
  const auto result = scd::detectOctreeChanges(*model, *target, c);
  ASSERT_EQ(result.clusters.size(), 1u);
  EXPECT_EQ(result.clusters[0].kind, scd::Kind::Missing);
  EXPECT_NEAR(result.clusters[0].center[2], 0.6, 1e-9);  // (support 0.45 + top 0.75) / 2
}

INSTANTIATE_TEST_SUITE_P(BothAlgorithms, RegistrationAndCentre,
                         ::testing::Values(scd::Algorithm::Fast, scd::Algorithm::Thesis),
                         [](const ::testing::TestParamInfo<scd::Algorithm>& info) { return scd::toString(info.param); });
