// detect: the detector core on octree files, results as JSON (see the package README).
#include <iostream>

#include "cli_options.h"
#include "detect_app.h"

int main(int argc, char** argv)
{
  namespace scd = spatial_change_detection;
  scd::CliOptions options;
  std::string error;
  if (!scd::parseCliOptions(argc, argv, &options, &error))
  {
    std::cerr << "detect: " << error << "\n" << scd::cliUsage();
    return 2;
  }
  if (options.help)
  {
    std::cout << scd::cliUsage();
    return 0;
  }
  return scd::runDetect(options, std::cerr);
}
