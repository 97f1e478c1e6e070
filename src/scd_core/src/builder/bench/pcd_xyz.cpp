#include "pcd_xyz.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace bench
{
octomap::Pointcloud readXyzPcd(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot open '" + path + "'");
  const auto fail = [&](const std::string& why) { return std::runtime_error("'" + path + "': " + why); };
  long points = -1;
  std::string line;
  while (std::getline(in, line))
  {
    std::istringstream s(line);
    std::string key, rest;
    s >> key;
    std::getline(s >> std::ws, rest);
    if ((key == "FIELDS" && rest != "x y z") || (key == "SIZE" && rest != "4 4 4") ||
        (key == "TYPE" && rest != "F F F"))
      throw fail(key + " '" + rest + "' (only x y z float32 is read)");
    if (key == "POINTS")
      points = std::stol(rest);
    if (key == "DATA")
    {
      if (rest != "binary")
        throw fail("DATA " + rest + " (only binary is read)");
      break;
    }
  }
  if (points < 0)
    throw fail("no POINTS before DATA");
  std::vector<float> xyz(std::size_t(points) * 3);
  if (!in.read(reinterpret_cast<char*>(xyz.data()), std::streamsize(xyz.size() * sizeof(float))))
    throw fail("shorter than its " + std::to_string(points) + " points");
  octomap::Pointcloud cloud;
  cloud.reserve(std::size_t(points));
  for (std::size_t i = 0; i < xyz.size(); i += 3)
    if (std::isfinite(xyz[i]) && std::isfinite(xyz[i + 1]) && std::isfinite(xyz[i + 2]))
      cloud.push_back(xyz[i], xyz[i + 1], xyz[i + 2]);
  return cloud;
}
}  // namespace bench
