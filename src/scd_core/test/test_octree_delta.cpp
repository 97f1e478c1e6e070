// Octree deltas: a receiver that applies each publication's delta to its copy holds the sender's
// tree node for node (as decoding the whole map would give), and compares to the same result.
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "scd_core/builder/changed_bounds.h"
#include "scd_core/builder/fast_integrator.h"
#include "scd_core/detection.h"
#include "scd_core/octree_delta.h"

namespace scd = spatial_change_detection;
namespace sb = spatial_change_detection::builder;

namespace
{
/// Scans of a wall at a random depth from a random origin, as in the changed-bounds test; dense
/// ones (a grid of rays) free whole blocks, which prune above the delta's cells and expand again.
void scan(std::mt19937* rng, sb::FastIntegrator& integrator, sb::ChangedBoundsTracker* tracker,
          octomap::OcTree* tree, bool dense = false)
{
  std::uniform_real_distribution<float> coord(-1.0f, 1.0f), depth(0.5f, 2.0f);
  const octomap::point3d origin(-0.3f, coord(*rng) * 0.5f, coord(*rng) * 0.5f);
  octomap::Pointcloud cloud;
  const float wall = depth(*rng);
  for (int i = 0; i < 400; ++i)
    cloud.push_back(octomap::point3d(wall + 0.1f * coord(*rng), coord(*rng), coord(*rng)));
  for (int y = -40; dense && y <= 40; ++y)
    for (int z = -40; z <= 40; ++z)
      cloud.push_back(octomap::point3d(2.5f, 0.05f * y, 0.05f * z));
  tracker->beforeScan(cloud, origin, integrator.config(), *tree);
  integrator.integrate(cloud, origin, *tree);
  tracker->afterScan(*tree);
}

std::size_t countNodes(const octomap::OcTree& tree)
{
  std::size_t n = 0;
  for (auto it = tree.begin_tree(); it != tree.end_tree(); ++it)
    ++n;
  return n;
}

scd::DetectionConfig detection()
{
  scd::DetectionConfig c;
  c.min_cells = 2;
  c.volume_threshold_m3 = 0.0;
  c.min_extent_m = 0.0;
  c.min_width_m = 0.0;
  return c;
}
}  // namespace

TEST(OctreeDelta, ReceiverAfterEveryDeltaEqualsTheSendersTree)
{
  std::size_t unknown_entries = 0, publications = 0;
  for (unsigned seed = 1; seed <= 10; ++seed)
  {
    std::mt19937 rng(seed);
    sb::IntegratorConfig config;
    config.resolution_m = seed % 2 ? 0.05 : 0.04;
    if (seed % 3 == 0)
      config.sensor_model.max_range_m = 1.2;
    sb::FastIntegrator integrator(config);
    auto sender = integrator.makeTree();
    auto receiver = integrator.makeTree();
    std::unique_ptr<octomap::OcTree> late;  // joins at publication 3 with a full map
    sb::ChangedBoundsTracker tracker(seed % 4 + 1);
    scd::DeltaEncoder encoder;
    std::size_t stateless_nodes = 0, encoded_nodes = 0;
    for (int publication = 0; publication < 8; ++publication, ++publications)
    {
      for (int s = 0; s <= publication % 3; ++s)
        scan(&rng, integrator, &tracker, sender.get(), seed % 2 == 0 && publication < 5);
      bool all = true;
      const std::vector<sb::KeyBounds> boxes = tracker.take(&all);
      ASSERT_FALSE(all);
      const scd::OctreeDelta full_cells = scd::extractDelta(*sender, boxes);
      const scd::OctreeDelta delta = encoder.extract(*sender, boxes);
      stateless_nodes += full_cells.log_odds.size();
      encoded_nodes += delta.log_odds.size();
      for (std::size_t i = 0; i < full_cells.keys.size(); ++i)
      {
        unknown_entries += full_cells.node_counts[i] == 0 ? 1 : 0;
      }
      std::string error, difference;
      // The stateless delta and the encoder's give the sender's tree, and so does the encoder's
      // to a receiver that started later from a full map.
      auto stateless = std::make_unique<octomap::OcTree>(*receiver);
      ASSERT_TRUE(scd::applyDelta(full_cells, stateless.get(), &error)) << error;
      ASSERT_TRUE(scd::sameOcTree(*sender, *stateless, &difference)) << "stateless: " << difference;
      ASSERT_TRUE(scd::applyDelta(delta, receiver.get(), &error)) << error;
      ASSERT_TRUE(scd::sameOcTree(*sender, *receiver, &difference))
          << "seed " << seed << " publication " << publication << ": " << difference;
      if (late)
      {
        ASSERT_TRUE(scd::applyDelta(delta, late.get(), &error)) << error;
        ASSERT_TRUE(scd::sameOcTree(*sender, *late, &difference)) << "late receiver: " << difference;
      }
      if (publication == 3)
        late = std::make_unique<octomap::OcTree>(*sender);
      EXPECT_EQ(receiver->size(), countNodes(*receiver));
      EXPECT_EQ(receiver->size(), sender->size());
    }
    EXPECT_LT(encoded_nodes, stateless_nodes) << "seed " << seed;  // unchanged cells stayed home
  }
  EXPECT_EQ(publications, 80u);
  EXPECT_GT(unknown_entries, 10u);  // cells the scans never reached
}

TEST(OctreeDelta, PrunedLeavesAboveTheCellsGoWholeAndExpandOnTheReceiver)
{
  octomap::OcTree sender(0.1), receiver(0.1);
  // A free 32^3 block prunes to one leaf at depth 11, above the delta's cells (depth 12).
  const sb::KeyBounds block{ octomap::OcTreeKey(32768, 32768, 32768), octomap::OcTreeKey(32799, 32799, 32799) };
  for (unsigned x = 32768; x < 32800; ++x)
    for (unsigned y = 32768; y < 32800; ++y)
      for (unsigned z = 32768; z < 32800; ++z)
        sender.updateNode(octomap::OcTreeKey(x, y, z), false);
  std::string error, difference;
  scd::OctreeDelta delta = scd::extractDelta(sender, { block });
  ASSERT_EQ(delta.keys.size(), 1u);  // eight cells, one leaf
  EXPECT_EQ(delta.depths[0], 11u);
  ASSERT_TRUE(scd::applyDelta(delta, &receiver, &error)) << error;
  EXPECT_TRUE(scd::sameOcTree(sender, receiver, &difference)) << difference;
  // One voxel hit: the sender expands the leaf on its path; the receiver, sent only the changed
  // cells, expands it likewise.
  const octomap::OcTreeKey voxel(32770, 32790, 32781);
  const sb::KeyBounds one{ voxel, voxel };
  for (bool occupied : { true, false })
  {
    const sb::KeyBounds before = sb::growToLeaves(sender, one);
    sender.updateNode(voxel, occupied);
    if (!occupied)  // back to the block's value: it prunes again
      sender.updateNode(voxel, false);
    delta = scd::extractDelta(sender, { sb::KeyBounds::unite(before, sb::growToLeaves(sender, one)) });
    ASSERT_TRUE(scd::applyDelta(delta, &receiver, &error)) << error;
    EXPECT_TRUE(scd::sameOcTree(sender, receiver, &difference)) << (occupied ? "hit: " : "freed: ") << difference;
    EXPECT_EQ(receiver.size(), countNodes(receiver));
  }
}

TEST(OctreeDelta, DetectionsOnTheReceiverEqualTheSenders)
{
  std::mt19937 rng(7);
  sb::IntegratorConfig config;
  config.resolution_m = 0.05;
  sb::FastIntegrator integrator(config);
  auto model = integrator.makeTree(), sender = integrator.makeTree(), receiver = integrator.makeTree();
  sb::ChangedBoundsTracker model_tracker, tracker;
  for (int s = 0; s < 6; ++s)
    scan(&rng, integrator, &model_tracker, model.get());
  for (int publication = 0; publication < 5; ++publication)
  {
    scan(&rng, integrator, &tracker, sender.get());
    bool all = true;
    std::string error;
    ASSERT_TRUE(scd::applyDelta(scd::extractDelta(*sender, tracker.take(&all)), receiver.get(), &error)) << error;
    const scd::DetectionResult full = scd::detectOctreeChanges(*model, *sender, detection());
    const scd::DetectionResult delta = scd::detectOctreeChanges(*model, *receiver, detection());
    ASSERT_TRUE(full.ok() && delta.ok()) << full.error << " | " << delta.error;
    ASSERT_FALSE(full.clusters.empty());
    ASSERT_EQ(full.clusters.size(), delta.clusters.size());
    for (std::size_t i = 0; i < full.clusters.size(); ++i)
    {
      EXPECT_EQ(full.clusters[i].kind, delta.clusters[i].kind);
      EXPECT_EQ(full.clusters[i].cells, delta.clusters[i].cells);
    }
  }
}

TEST(OctreeDelta, AnUnknownCellDeletesTheReceiversNodesThere)
{
  octomap::OcTree sender(0.1), receiver(0.1);
  receiver.updateNode(octomap::OcTreeKey(32768, 32768, 32768), true);
  receiver.updateNode(octomap::OcTreeKey(33000, 33000, 33000), true);
  const sb::KeyBounds box{ octomap::OcTreeKey(32760, 32760, 32760), octomap::OcTreeKey(32770, 32770, 32770) };
  sender.updateNode(octomap::OcTreeKey(33000, 33000, 33000), true);
  const scd::OctreeDelta delta = scd::extractDelta(sender, { box });
  std::string error, difference;
  ASSERT_TRUE(scd::applyDelta(delta, &receiver, &error)) << error;
  EXPECT_TRUE(scd::sameOcTree(sender, receiver, &difference)) << difference;
  EXPECT_EQ(receiver.size(), countNodes(receiver));
  // The sender's map emptied: the receiver's root goes too.
  octomap::OcTree empty(0.1);
  const sb::KeyBounds far{ octomap::OcTreeKey(32990, 32990, 32990), octomap::OcTreeKey(33010, 33010, 33010) };
  ASSERT_TRUE(scd::applyDelta(scd::extractDelta(empty, { far }), &receiver, &error)) << error;
  EXPECT_EQ(receiver.size(), 0u);
  EXPECT_EQ(receiver.getRoot(), nullptr);
}

TEST(OctreeDelta, MalformedDeltasAreRefusedAndTheTreeStays)
{
  octomap::OcTree sender(0.1), receiver(0.1);
  sender.updateNode(octomap::OcTreeKey(32768, 32768, 32768), true);
  const sb::KeyBounds box{ octomap::OcTreeKey(32768, 32768, 32768), octomap::OcTreeKey(32768, 32768, 32768) };
  const scd::OctreeDelta good = scd::extractDelta(sender, { box });
  ASSERT_EQ(good.keys.size(), 1u);
  ASSERT_EQ(good.node_counts[0], 5u);  // the cell and the chain of four levels to the voxel
  std::vector<std::pair<std::string, scd::OctreeDelta>> bad(6, { "", good });
  bad[0].first = "cell depth";
  bad[0].second.cell_depth = 13;
  bad[1].first = "unequal lengths";
  bad[1].second.depths.push_back(12);
  bad[2].first = "do not match their child masks";
  bad[2].second.child_masks[4] = 1;  // a child below the deepest level
  bad[3].first = "beyond the entries";
  bad[3].second.log_odds.push_back(0.f);
  bad[3].second.child_masks.push_back(0);
  bad[4].first = "depth 13";
  bad[4].second.depths[0] = 13;
  bad[5].first = "do not match";
  bad[5].second.log_odds[2] = std::numeric_limits<float>::quiet_NaN();
  for (const auto& [expected, delta] : bad)
  {
    std::string error;
    EXPECT_FALSE(scd::applyDelta(delta, &receiver, &error)) << expected;
    EXPECT_NE(error.find(expected), std::string::npos) << error;
    EXPECT_EQ(receiver.size(), 0u) << expected;
  }
  std::string error;
  EXPECT_TRUE(scd::applyDelta(good, &receiver, &error)) << error;
  EXPECT_EQ(receiver.size(), 17u);  // root + 11 inner levels + the cell's 5
}

TEST(OctreeDelta, SameOcTreeNamesTheFirstDifference)
{
  octomap::OcTree a(0.1), b(0.1);
  std::string difference;
  EXPECT_TRUE(scd::sameOcTree(a, b, &difference));
  a.updateNode(octomap::OcTreeKey(32768, 32768, 32768), true);
  EXPECT_FALSE(scd::sameOcTree(a, b, &difference));
  EXPECT_NE(difference.find("tree ends"), std::string::npos) << difference;
  b.updateNode(octomap::OcTreeKey(32768, 32768, 32768), false);
  EXPECT_FALSE(scd::sameOcTree(a, b, &difference));
  EXPECT_NE(difference.find("log-odds"), std::string::npos) << difference;
}
