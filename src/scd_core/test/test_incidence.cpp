// The head-on test (incidence.h): a missing cell the live cameras only grazed is no evidence.
#include <gtest/gtest.h>

#include "scene.h"
#include "scd_core/incidence.h"

#include <cmath>
#include <memory>
#include <vector>

namespace scd = spatial_change_detection;

namespace
{
constexpr double kRes = 0.1;

/// Free space over [0, 6] x [0, 6] x [0, 2] with a floor slab (occupied) at z in [0, 0.1).
std::unique_ptr<octomap::OcTree> floorRoom()
{
  auto tree = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 6, 6, 2 });
  scd_test::fillBox(tree.get(), { 0, 0, 0 }, { 6, 6, kRes }, true);
  scd_test::finish(tree.get());
  return tree;
}

/// The whole room free (the target of a floor that went missing).
std::unique_ptr<octomap::OcTree> emptyRoom()
{
  auto tree = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 6, 6, 2 });
  scd_test::finish(tree.get());
  return tree;
}

/// A camera at `p` looking at `at` (optical axes from the look direction, world z up).
scd::CameraView lookAt(const scd::Vec3& p, const scd::Vec3& at)
{
  scd::CameraView v;
  v.position_m = p;
  scd::Vec3 f{ { at[0] - p[0], at[1] - p[1], at[2] - p[2] } };
  const double n = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  for (double& x : f)
    x /= n;
  v.forward = f;
  // right = forward x up, normalised; down = forward x right.
  scd::Vec3 r{ { f[1], -f[0], 0.0 } };
  const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1]);
  r = { { r[0] / rn, r[1] / rn, 0.0 } };
  v.right = r;
  v.down = { { f[1] * r[2] - f[2] * r[1], f[2] * r[0] - f[0] * r[2], f[0] * r[1] - f[1] * r[0] } };
  return v;
}

/// A missing cluster of the floor cells under [x0, x1] x [y0, y1].
scd::Cluster floorCluster(const octomap::OcTree& tree, double x0, double x1, double y0, double y1)
{
  scd::Cluster c;
  c.kind = scd::Kind::Missing;
  for (double x = x0 + kRes / 2; x < x1; x += kRes)
    for (double y = y0 + kRes / 2; y < y1; y += kRes)
      c.cells.push_back(scd_test::cellAt(tree, x, y, kRes / 2));
  c.cell_count = c.cells.size();
  return c;
}
}  // namespace

TEST(Incidence, FloorNormalPointsUp)
{
  const auto model = floorRoom();
  scd::Vec3 n{ { 0, 0, 0 } };
  ASSERT_TRUE(scd::surfaceNormal(*model, scd_test::cellAt(*model, 3.05, 3.05, 0.05), scd::EvidenceRule(), &n));
  EXPECT_GT(n[2], 0.95);
}

TEST(Incidence, CellWithoutFreeNeighboursHasNoNormal)
{
  auto model = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 2, 2, 2 });
  scd_test::fillBox(model.get(), { 0, 0, 0 }, { 2, 2, 2 }, true);
  scd_test::finish(model.get());
  scd::Vec3 n{ { 0, 0, 0 } };
  EXPECT_FALSE(scd::surfaceNormal(*model, scd_test::cellAt(*model, 1.05, 1.05, 1.05), scd::EvidenceRule(), &n));
}

TEST(Incidence, FloorSeenFromAboveIsHeadOnFromFarAwayOnlyGrazed)
{
  const auto model = floorRoom();
  const auto target = emptyRoom();
  const scd::Cell cell = scd_test::cellAt(*model, 3.05, 3.05, 0.05);
  const scd::HeadOnConfig config;
  // 1.5 m up, 1 m aside: 34 deg from the normal.
  EXPECT_TRUE(scd::seenHeadOn(cell, *model, *target, { lookAt({ 2.05, 3.05, 1.55 }, { 3.05, 3.05, 0.05 }) }, config,
                              scd::EvidenceRule()));
  // 0.5 m up, 3 m aside: 80 deg, a grazing ray.
  EXPECT_FALSE(scd::seenHeadOn(cell, *model, *target, { lookAt({ 0.05, 3.05, 0.55 }, { 3.05, 3.05, 0.05 }) }, config,
                               scd::EvidenceRule()));
}

TEST(Incidence, CellOutsideTheFrustumOrRangeIsNotSeen)
{
  const auto model = floorRoom();
  const auto target = emptyRoom();
  const scd::Cell cell = scd_test::cellAt(*model, 3.05, 3.05, 0.05);
  const scd::HeadOnConfig config;
  // Looking the other way, from where the cell would be head-on.
  EXPECT_FALSE(scd::seenHeadOn(cell, *model, *target, { lookAt({ 2.05, 3.05, 1.55 }, { 0.05, 3.05, 1.55 }) }, config,
                               scd::EvidenceRule()));
  scd::HeadOnConfig short_range = config;
  short_range.max_range_m = 1.0;
  EXPECT_FALSE(scd::seenHeadOn(cell, *model, *target, { lookAt({ 2.05, 3.05, 1.55 }, { 3.05, 3.05, 0.05 }) },
                               short_range, scd::EvidenceRule()));
}

TEST(Incidence, OccluderInTheTargetHidesTheCell)
{
  const auto model = floorRoom();
  auto target = emptyRoom();
  scd_test::fillBox(target.get(), { 2.4, 2.5, 0.6 }, { 2.8, 3.6, 1.0 }, true);  // a slab on the line of sight
  scd_test::finish(target.get());
  EXPECT_FALSE(scd::seenHeadOn(scd_test::cellAt(*model, 3.05, 3.05, 0.05), *model, *target,
                               { lookAt({ 2.05, 3.05, 1.55 }, { 3.05, 3.05, 0.05 }) }, scd::HeadOnConfig(),
                               scd::EvidenceRule()));
}

TEST(Incidence, GrazedMissingClusterIsDroppedHeadOnOneKept)
{
  const auto model = floorRoom();
  const auto target = emptyRoom();
  const std::vector<scd::Cluster> clusters = { floorCluster(*model, 2.5, 3.0, 2.5, 3.0),
                                               floorCluster(*model, 4.5, 5.0, 2.5, 3.0) };
  const scd::HeadOnConfig config;
  // Above beside the first patch; the second is 62 deg off its normal (and out of the frustum).
  const std::vector<scd::CameraView> above = { lookAt({ 2.0, 2.75, 1.5 }, { 2.75, 2.75, 0.05 }) };
  std::vector<scd::Cluster> kept = clusters;
  EXPECT_EQ(scd::dropGrazedMissing(&kept, *model, *target, above, config, scd::EvidenceRule(), 10), 1u);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_LT(kept[0].cells.front().box(kRes).center()[0], 3.0);

  const std::vector<scd::CameraView> grazing = { lookAt({ 0.05, 2.75, 0.55 }, { 3.0, 2.75, 0.05 }) };
  kept = clusters;
  EXPECT_EQ(scd::dropGrazedMissing(&kept, *model, *target, grazing, config, scd::EvidenceRule(), 10), 2u);

  kept = clusters;  // no views known: no evidence either way, nothing dropped
  EXPECT_EQ(scd::dropGrazedMissing(&kept, *model, *target, {}, config, scd::EvidenceRule(), 10), 0u);
}

TEST(Incidence, ExceedingClustersAreLeftAlone)
{
  const auto model = floorRoom();
  const auto target = emptyRoom();
  std::vector<scd::Cluster> clusters = { floorCluster(*model, 2.5, 3.0, 2.5, 3.0) };
  clusters[0].kind = scd::Kind::Exceeding;
  const std::vector<scd::CameraView> grazing = { lookAt({ 0.05, 2.75, 0.55 }, { 3.0, 2.75, 0.05 }) };
  EXPECT_EQ(scd::dropGrazedMissing(&clusters, *model, *target, grazing, scd::HeadOnConfig(), scd::EvidenceRule(), 10),
            0u);
}

TEST(Incidence, ViewSetKeepsSpacedViewsOnly)
{
  scd::CameraViewSet set(0.05, 5.0);
  EXPECT_TRUE(set.add(lookAt({ 1, 1, 1 }, { 1, 2, 1 })));
  EXPECT_FALSE(set.add(lookAt({ 1.01, 1, 1 }, { 1.01, 2, 1 })));  // standing still
  EXPECT_TRUE(set.add(lookAt({ 1.01, 1, 1 }, { 2, 1, 1 })));      // turned 90 deg
  EXPECT_TRUE(set.add(lookAt({ 1.2, 1, 1 }, { 1.2, 2, 1 })));     // moved on
  EXPECT_EQ(set.views().size(), 3u);
  set.clear();
  EXPECT_TRUE(set.views().empty());
}

TEST(Incidence, ConfigValidation)
{
  scd::HeadOnConfig c;
  EXPECT_EQ(c.validate(), "");
  c.max_incidence_deg = 0.0;
  EXPECT_NE(c.validate(), "");
  c = scd::HeadOnConfig();
  c.max_range_m = -1.0;
  EXPECT_NE(c.validate(), "");
  c = scd::HeadOnConfig();
  c.hfov_deg = 200.0;
  EXPECT_NE(c.validate(), "");
}

namespace
{
/// An exceeding cluster of the cells in [x0, x1) x [0, 0.3) x [0.5, 0.6): a box face in the target.
scd::Cluster exceedingFace(const octomap::OcTree& tree, double x0, double x1)
{
  scd::Cluster c;
  c.kind = scd::Kind::Exceeding;
  for (double x = x0 + kRes / 2; x < x1; x += kRes)
    for (double y = kRes / 2; y < 0.3; y += kRes)
      c.cells.push_back(scd_test::cellAt(tree, x, y, 0.55));
  return c;
}
}  // namespace

TEST(Incidence, ExceedingWhereTheModelWasOnlyGrazedIsDropped)
{
  // The model: clamped free (looked at) over x < 1, one miss (p 0.4, a grazing ray) beyond.
  auto model = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 1, 1, 1 });
  for (double x = 1 + kRes / 2; x < 2; x += kRes)
    for (double y = kRes / 2; y < 1; y += kRes)
      for (double z = kRes / 2; z < 1; z += kRes)
        model->setNodeValue(x, y, z, octomap::logodds(0.4), true);
  scd_test::finish(model.get());
  // Firm under all, none, 6 of 8 and 4 of 10 columns of cells.
  std::vector<scd::Cluster> clusters = { exceedingFace(*model, 0.2, 0.8), exceedingFace(*model, 1.2, 1.8),
                                         exceedingFace(*model, 0.4, 1.2), exceedingFace(*model, 0.6, 1.6) };
  clusters.push_back(clusters[1]);
  clusters.back().kind = scd::Kind::Missing;  // only exceeding clusters are tested
  EXPECT_EQ(scd::dropWeaklyFreeExceeding(&clusters, *model, 0.2, 0.5), 2u);
  ASSERT_EQ(clusters.size(), 3u);
  EXPECT_EQ(clusters[0].cells.size(), 18u);
  EXPECT_EQ(clusters[1].cells.size(), 24u);
  EXPECT_EQ(clusters[2].kind, scd::Kind::Missing);
}

TEST(Incidence, ExceedingFractionZeroDropsNothing)
{
  auto model = scd_test::freeSpace(kRes, { 0, 0, 0 }, { 1, 1, 1 });
  model->setNodeValue(0.55, 0.05, 0.55, octomap::logodds(0.4), true);
  scd_test::finish(model.get());
  std::vector<scd::Cluster> clusters = { exceedingFace(*model, 0.5, 0.6) };
  EXPECT_EQ(scd::dropWeaklyFreeExceeding(&clusters, *model, 0.2, 0.0), 0u);
  EXPECT_EQ(scd::dropWeaklyFreeExceeding(&clusters, *model, 0.2, 0.5), 0u);  // 2 of 3 cells firm
  EXPECT_EQ(scd::dropWeaklyFreeExceeding(&clusters, *model, 0.2, 0.7), 1u);
}
