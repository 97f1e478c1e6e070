// Writes the detector benchmark's model/target octree pairs and the changes between them.
//   scd_bench_scenes racks N RES OUTDIR [one]   N racks at RES [m]: 3 boxes removed, 3 added
//     (one: a single box removed); OUTDIR/stats.json: liboctomap's memoryUsage of the model tree
//   scd_bench_scenes map IN.bt OUTDIR     a real map: 3 boxes added in free space, one area cleared
// OUTDIR gets model.bt, target.bt and changes.json ([{kind, min, max}] in metres).
#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "scd_core/compact_octree.h"
#include "scd_core/octree_io.h"
#include "synthetic_scene.h"

namespace scd = spatial_change_detection;
using scd_bench::BoundingBox;

namespace
{
struct Change
{
  const char* kind;
  BoundingBox box;
};

void writeChanges(const std::string& path, const std::vector<Change>& changes)
{
  std::ofstream out(path);
  out << "[\n";
  for (std::size_t i = 0; i < changes.size(); ++i)
  {
    const scd::Vec3 lo = changes[i].box.min(), hi = changes[i].box.max();
    char line[256];
    std::snprintf(line, sizeof(line), "  {\"kind\": \"%s\", \"min\": [%.6f, %.6f, %.6f], \"max\": [%.6f, %.6f, %.6f]}%s\n",
                  changes[i].kind, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], i + 1 < changes.size() ? "," : "");
    out << line;
  }
  out << "]\n";
}

bool save(const octomap::OcTree& tree, const std::string& path)
{
  std::string error;
  if (!scd::writeOcTreeFile(tree, path, &error))
    std::cerr << error << "\n";
  return error.empty();
}

/// liboctomap's own figures for a tree (what it holds in memory) and the compact tree's, for memory
/// per m^2 of rack face.
void writeStats(const std::string& path, const octomap::OcTree& tree, int racks)
{
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
    return;
  std::fprintf(f,
               "{\"memory_usage_bytes\": %zu, \"compact_bytes\": %zu, \"nodes\": %zu, \"leaves\": %zu, "
               "\"rack_face_m2\": %.3f}\n",
               tree.memoryUsage(), scd::CompactOcTree(tree).memoryUsage(), tree.size(), tree.getNumLeafNodes(),
               racks * 1.2 * 2.0);
  std::fclose(f);
}

/// changes = 3: 3 boxes removed and 3 added; changes = 1: one box removed (the 1-box-change case).
int racks(int n, double resolution, const std::string& dir, int changes_made)
{
  scd_bench::Scene model = scd_bench::rackScene(n), target = model;
  const std::vector<BoundingBox> slots = scd_bench::boxSlots(n);
  std::vector<Change> changes;
  const std::size_t boxes_before = target.objects.size() - slots.size() - 1;  // slots come last but the floor
  for (int k = 0; k < changes_made; ++k)
  {
    // Spread over the map: rack k*n/3, lower shelves alternating, a different box position each.
    const std::size_t slot = static_cast<std::size_t>((k * n) / 3) * 6 + (k % 2) * 3 + k % 3;
    target.objects[boxes_before + slot] = BoundingBox();         // empty box: removed
    changes.push_back({ "missing", slots[slot] });
    if (changes_made == 1)
      break;
    const BoundingBox added = BoundingBox::fromMinMax({ slots[slot].min()[0], slots[slot].min()[1], 1.72 },
                                                      { slots[slot].max()[0], slots[slot].max()[1], 1.92 },
                                                      scd::BoxState::Occupied);  // onto the top shelf
    target.objects.push_back(added);
    changes.push_back({ "exceeding", added });
  }
  const std::unique_ptr<octomap::OcTree> model_tree = scd_bench::buildTree(model, resolution);
  if (!save(*model_tree, dir + "/model.bt") || !save(*scd_bench::buildTree(target, resolution), dir + "/target.bt"))
    return 1;
  writeChanges(dir + "/changes.json", changes);
  writeStats(dir + "/stats.json", *model_tree, n);
  return 0;
}

/// Key box [lo, lo + n) on every axis as metres.
BoundingBox keyBox(const octomap::OcTree& tree, const octomap::OcTreeKey& lo, int n)
{
  const double res = tree.getResolution();
  const octomap::point3d a = tree.keyToCoord(lo);
  return BoundingBox::fromMinMax({ a.x() - 0.5 * res, a.y() - 0.5 * res, a.z() - 0.5 * res },
                                 { a.x() + (n - 0.5) * res, a.y() + (n - 0.5) * res, a.z() + (n - 0.5) * res });
}

/// Counts the voxels of the key box by state: [unknown, free, occupied].
std::array<int, 3> census(const octomap::OcTree& tree, const octomap::OcTreeKey& lo, int n)
{
  std::array<int, 3> counts{ { 0, 0, 0 } };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
      {
        const auto* node = tree.search(octomap::OcTreeKey(lo[0] + i, lo[1] + j, lo[2] + k));
        ++counts[node ? (tree.isNodeOccupied(node) ? 2 : 1) : 0];
      }
  return counts;
}

void paint(octomap::OcTree* tree, const octomap::OcTreeKey& lo, int n, bool occupied_only, float log_odds)
{
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
      {
        const octomap::OcTreeKey key(lo[0] + i, lo[1] + j, lo[2] + k);
        const auto* node = tree->search(key);
        if (!occupied_only || (node && tree->isNodeOccupied(node)))
          tree->setNodeValue(key, log_odds);
      }
}

int realMap(const std::string& in, const std::string& dir)
{
  std::string error;
  auto model = scd::readOcTreeFile(in, &error);
  if (!model)
    return std::cerr << error << "\n", 1;
  octomap::OcTree target(*model);
  double x0, y0, z0, x1, y1, z1;
  model->getMetricMin(x0, y0, z0);
  model->getMetricMax(x1, y1, z1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1), uz(z0, z1);
  std::vector<Change> changes;
  int added = 0, cleared = 0;
  for (int attempt = 0; attempt < 200000 && (added < 3 || cleared < 1); ++attempt)
  {
    const octomap::OcTreeKey lo = model->coordToKey(ux(rng), uy(rng), uz(rng));
    bool apart = true;
    for (const Change& c : changes)
      apart = apart && !c.box.isNeighbour(keyBox(*model, lo, 10), 0.5);
    if (!apart)
      continue;
    const auto counts = census(*model, lo, added < 3 ? 6 : 10);
    if (added < 3 && counts[1] == 216)  // a 0.48 m cube of known free space: put a box there
    {
      paint(&target, lo, 6, false, target.getClampingThresMaxLog());
      changes.push_back({ "exceeding", keyBox(*model, lo, 6) });
      ++added;
    }
    else if (added == 3 && cleared < 1 && counts[2] >= 40 && counts[0] == 0)  // 0.8 m of wall: clear it
    {
      paint(&target, lo, 10, true, target.getClampingThresMinLog());
      changes.push_back({ "missing", keyBox(*model, lo, 10) });
      ++cleared;
    }
  }
  target.updateInnerOccupancy();
  target.prune();
  if (!save(*model, dir + "/model.bt") || !save(target, dir + "/target.bt"))
    return 1;
  writeChanges(dir + "/changes.json", changes);
  return added == 3 && cleared == 1 ? 0 : (std::cerr << "could not place all changes\n", 1);
}
}  // namespace

int main(int argc, char** argv)
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "racks" && (argc == 5 || (argc == 6 && std::string(argv[5]) == "one")))
    return racks(std::stoi(argv[2]), std::stod(argv[3]), argv[4], argc == 6 ? 1 : 3);
  if (mode == "map" && argc == 4)
    return realMap(argv[2], argv[3]);
  std::cerr << "usage: scd_bench_scenes racks N RES OUTDIR [one] | scd_bench_scenes map IN.bt OUTDIR\n";
  return 2;
}
