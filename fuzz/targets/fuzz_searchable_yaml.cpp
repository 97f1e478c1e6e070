// loadSearchableFile on arbitrary text: true with a box the detector accepts, or false with a
// reason; never a throw or a crash.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "scd_core/regions_io.h"
#include "temp_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  const std::string& path = scd_fuzz::writeInput(".searchable.yaml", "", data, size);
  spatial_change_detection::SearchableBox box;
  std::string error;
  const bool ok = spatial_change_detection::loadSearchableFile(path, &box, &error);
  if (ok != error.empty())
    std::abort();
  if (ok)
  {
    spatial_change_detection::DetectionConfig config;
    config.searchable = box;
    if (!config.validate().empty())
      std::abort();
  }
  return 0;
}
