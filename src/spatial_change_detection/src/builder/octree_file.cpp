#include "spatial_change_detection/builder/octree_file.h"

namespace spatial_change_detection
{
namespace builder
{
namespace
{
bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool fail(std::string* error, const std::string& what)
{
  if (error)
    *error = what;
  return false;
}
}  // namespace

bool saveOctree(const octomap::OcTree& tree, const std::string& path, std::string* error)
{
  bool ok = false;
  if (endsWith(path, ".bt"))
    ok = tree.writeBinaryConst(path);
  else if (endsWith(path, ".ot"))
    ok = tree.write(path);
  else
    return fail(error, "octree file '" + path + "' must end in .bt (binary) or .ot (full)");
  return ok || fail(error, "cannot write octree file '" + path + "'");
}

}  // namespace builder
}  // namespace spatial_change_detection
