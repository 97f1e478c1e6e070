// Octree files, regions and searchable YAML loaders, bounding box and cell geometry.
#include <cstdio>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "scd_core/testing/leaf_set.h"
#include "scene.h"
#include "scd_core/cell.h"
#include "scd_core/octree_io.h"
#include "scd_core/regions_io.h"

namespace scd = spatial_change_detection;

namespace
{
std::string tempPath(const std::string& name)
{
  return ::testing::TempDir() + "scd_core_io_" + name;
}

void writeText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}
}  // namespace

TEST(OctreeFiles, BinaryAndFullFilesRoundTrip)
{
  auto tree = scd_test::freeSpace(0.05, { 0, 0, 0 }, { 0.4, 0.4, 0.4 });
  scd_test::fillBox(tree.get(), { 0.1, 0.1, 0.1 }, { 0.2, 0.3, 0.2 }, true);
  scd_test::finish(tree.get());
  for (const std::string ext : { ".bt", ".ot" })
  {
    const std::string path = tempPath("roundtrip" + ext);
    std::string error;
    ASSERT_TRUE(scd::writeOcTreeFile(*tree, path, &error)) << error;
    auto back = scd::readOcTreeFile(path, &error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(scd_test::leafSet(*back), scd_test::leafSet(*tree)) << ext;
    EXPECT_DOUBLE_EQ(back->getResolution(), 0.05);
  }
}

TEST(OctreeFiles, MissingGarbageAndTruncatedFilesAreErrors)
{
  std::string error;
  EXPECT_FALSE(scd::readOcTreeFile(tempPath("does_not_exist.bt"), &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos);
  writeText(tempPath("garbage.ot"), "hello world\n");
  EXPECT_FALSE(scd::readOcTreeFile(tempPath("garbage.ot"), &error));
  EXPECT_NE(error.find("not an OctoMap file"), std::string::npos) << error;
  writeText(tempPath("ones.bt"), "# Octomap OcTree binary file\nid OcTree\nsize 1\nres 0.1\ndata\n" +
                                      std::string(64, '\xff'));
  EXPECT_FALSE(scd::readOcTreeFile(tempPath("ones.bt"), &error));
  EXPECT_NE(error.find("malformed"), std::string::npos) << error;
  writeText(tempPath("unknown.ot"), "# Octomap OcTree file\nid FancyOcTree\nsize 1\nres 0.1\ndata\n1234");
  EXPECT_FALSE(scd::readOcTreeFile(tempPath("unknown.ot"), &error));
  EXPECT_NE(error.find("FancyOcTree"), std::string::npos) << error;
}

// Found by fuzz_octree_ot (fuzz/corpus/octree_ot/crash-bare-root-roundtrip.ot): liboctomap reads
// a binary body with the root alone as one occupied leaf 2^16 voxels wide; nothing is known there.
TEST(OctreeFiles, BinaryBodyOfABareRootIsAnEmptyTree)
{
  std::string error;
  const std::string bare_root(2, '\0');
  auto tree = scd::decodeTree("OcTree", 0.1, true, bare_root.data(), bare_root.size(), &error);
  ASSERT_TRUE(tree) << error;
  EXPECT_EQ(tree->size(), 0u);

  // A full ColorOcTree of a bare free root is converted through that binary body: unknown, not occupied.
  writeText(tempPath("bare_root.ot"), "# Octomap OcTree file\nid ColorOcTree\nsize 1\nres 0.1\ndata\n" +
                                          std::string("\x83\x99\xcf\xbe\x01\x02\x03\x00", 8));
  auto octree = scd::readOcTreeFile(tempPath("bare_root.ot"), &error);
  ASSERT_TRUE(octree) << error;
  EXPECT_EQ(octree->getNumLeafNodes(), 0u);
}

TEST(RegionsYaml, ParsesValidRegionsSortedByIdAndSkipsInvalidOnesWithReasons)
{
  const std::string text = R"(
frame_id: map
regions:
  r2: {name: "rack R1 level 2", center: [1, 2, 0.5], size: [0.4, 0.3, 0.2], state: occupied}
  r1: {name: free shelf, center: [0, 0, 0], size: [1, 1, 1], state: free}
  flat: {center: [0, 0, 0], size: [1, 0, 1], state: free}
  weird: {center: [0, 0, 0], size: [1, 1, 1], state: maybe}
  short: {center: [0, 0], size: [1, 1, 1], state: free}
  nan: {center: [.nan, 0, 0], size: [1, 1, 1], state: free}
)";
  scd::RegionSet set;
  std::vector<std::string> errors;
  ASSERT_TRUE(scd::parseRegionsYaml(text, &set, &errors));
  EXPECT_EQ(set.frame_id, "map");
  ASSERT_EQ(set.regions.size(), 2u);
  EXPECT_EQ(set.regions[0].id, "r1");
  EXPECT_EQ(set.regions[1].name, "rack R1 level 2");
  EXPECT_EQ(set.regions[1].box.state(), scd::BoxState::Occupied);
  EXPECT_DOUBLE_EQ(set.regions[1].box.size()[1], 0.3);
  EXPECT_EQ(errors.size(), 4u);
}

TEST(RegionsYaml, RejectsTextWithoutRegionsMap)
{
  scd::RegionSet set;
  std::vector<std::string> errors;
  EXPECT_FALSE(scd::parseRegionsYaml("frame_id: world\n", &set, &errors));
  EXPECT_FALSE(scd::parseRegionsYaml("regions: [1, 2\n", &set, &errors));
  EXPECT_FALSE(scd::loadRegionsFile(tempPath("nope.yaml"), &set, &errors));
  EXPECT_EQ(errors.size(), 3u);
}

TEST(SearchableYaml, ParsesBoxAndRejectsMinNotBelowMax)
{
  scd::SearchableBox box;
  std::string error;
  ASSERT_TRUE(scd::parseSearchableYaml("frame_id: world\nmin: [0, -1, 0]\nmax: [2, 1, 1.5]\n", &box, &error)) << error;
  EXPECT_DOUBLE_EQ(box.box.min()[1], -1.0);
  EXPECT_DOUBLE_EQ(box.box.max()[2], 1.5);
  EXPECT_FALSE(scd::parseSearchableYaml("min: [0, 0, 0]\nmax: [2, 0, 1]\n", &box, &error));
  EXPECT_FALSE(scd::parseSearchableYaml("min: [0, 0]\nmax: [2, 1, 1]\n", &box, &error));
  EXPECT_FALSE(scd::parseSearchableYaml("min: [a, 0, 0]\nmax: [2, 1, 1]\n", &box, &error));
}

TEST(BoundingBox, SharedFacesTouchButDoNotOverlap)
{
  const scd::BoundingBox a({ 0.5, 0.5, 0.5 }, { 1, 1, 1 }), b({ 1.5, 0.5, 0.5 }, { 1, 1, 1 });
  EXPECT_FALSE(a.overlaps(b));
  EXPECT_TRUE(a.isNeighbour(b, 1e-6));
  const scd::BoundingBox c({ 2.6, 0.5, 0.5 }, { 1, 1, 1 });
  EXPECT_FALSE(a.isNeighbour(c, 1e-6));
  EXPECT_TRUE(a.overlaps(scd::BoundingBox({ 0.9, 0.9, 0.9 }, { 0.5, 0.5, 0.5 })));
  EXPECT_DOUBLE_EQ(a.volume(), 1.0);
}

TEST(Cell, BoxMatchesOctomapCoordinatesAtEveryDepth)
{
  octomap::OcTree tree(0.05);
  const octomap::OcTreeKey key = tree.coordToKey(0.33, -1.21, 2.0);
  for (int depth : { 16, 15, 12, 8 })
  {
    scd::Cell cell;
    cell.depth = depth;
    for (int i = 0; i < 3; ++i)
      cell.index[i] = key[i] >> (16 - depth);
    const octomap::point3d centre = tree.keyToCoord(key, depth);
    const scd::BoundingBox box = cell.box(0.05);
    EXPECT_NEAR(box.center()[0], centre.x(), 1e-6);
    EXPECT_NEAR(box.center()[1], centre.y(), 1e-6);
    EXPECT_NEAR(box.center()[2], centre.z(), 1e-6);
    EXPECT_NEAR(box.size()[0], tree.getNodeSize(depth), 1e-9);
  }
}
