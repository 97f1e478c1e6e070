// loadRegionsFile on arbitrary text: it must return (true with valid regions, or false with a
// reason), never throw or crash. Every region it keeps must pass validateRegion.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "scd_core/regions_io.h"
#include "temp_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  const std::string& path = scd_fuzz::writeInput(".regions.yaml", "", data, size);
  spatial_change_detection::RegionSet set;
  std::vector<std::string> errors;
  const bool ok = spatial_change_detection::loadRegionsFile(path, &set, &errors);
  if (!ok && errors.empty())
    std::abort();
  for (const auto& region : set.regions)
  {
    if (!spatial_change_detection::validateRegion(region).empty())
      std::abort();
  }
  return 0;
}
