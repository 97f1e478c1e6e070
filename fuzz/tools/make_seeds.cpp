// Writes the tiny octree seeds of fuzz/corpus/ with liboctomap itself, so the seeds are files the
// library really produces (run by scripts/fuzz.sh --seeds; the output is committed).
//   make_seeds OUT_DIR   writes OUT_DIR/{octree_bt,octree_ot,octomap_msg}/seed_*
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <octomap/OcTreeStamped.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
template <class Tree>
void fill(Tree& tree)
{
  tree.updateNode(octomap::point3d(0.05f, 0.05f, 0.05f), true);
  tree.updateNode(octomap::point3d(0.15f, 0.05f, 0.05f), false);
  tree.updateNode(octomap::point3d(-0.3f, 0.2f, 0.1f), true);
}

void save(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

/// A .bt/.ot file without its first line: the file targets put that line back themselves.
std::string withoutFirstLine(const std::string& file)
{
  return file.substr(file.find('\n') + 1);
}

/// The octomap_msg target's input: 1 byte flags, 1 byte id choice, 8 bytes resolution, body.
std::string messageSeed(bool binary, unsigned char id_choice, double resolution, const std::string& body)
{
  std::string out;
  out.push_back(binary ? 1 : 0);
  out.push_back(static_cast<char>(id_choice));
  out.append(reinterpret_cast<const char*>(&resolution), sizeof(resolution));
  return out + body;
}
}  // namespace

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::cerr << "usage: make_seeds OUT_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  octomap::OcTree tree(0.1);
  fill(tree);
  octomap::ColorOcTree color(0.05);
  fill(color);
  octomap::OcTreeStamped stamped(0.2);
  fill(stamped);

  std::ostringstream bt, ot, ot_color, ot_stamped, empty_bt;
  tree.writeBinaryConst(bt);
  tree.write(ot);
  color.write(ot_color);
  stamped.write(ot_stamped);
  octomap::OcTree(0.1).writeBinaryConst(empty_bt);
  save(dir + "/octree_bt/seed_octree.bt", withoutFirstLine(bt.str()));
  save(dir + "/octree_bt/seed_empty.bt", withoutFirstLine(empty_bt.str()));
  save(dir + "/octree_ot/seed_octree.ot", withoutFirstLine(ot.str()));
  save(dir + "/octree_ot/seed_color.ot", withoutFirstLine(ot_color.str()));
  save(dir + "/octree_ot/seed_stamped.ot", withoutFirstLine(ot_stamped.str()));

  std::ostringstream body_bin, body_full, body_color;
  tree.writeBinaryData(body_bin);
  tree.writeData(body_full);
  color.writeData(body_color);
  save(dir + "/octomap_msg/seed_binary", messageSeed(true, 0, 0.1, body_bin.str()));
  save(dir + "/octomap_msg/seed_full", messageSeed(false, 0, 0.1, body_full.str()));
  save(dir + "/octomap_msg/seed_color", messageSeed(false, 1, 0.05, body_color.str()));
  return 0;
}
