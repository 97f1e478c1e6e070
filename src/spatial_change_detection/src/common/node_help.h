#pragma once
// `--help` for the C++ nodes, answered before the first NodeHandle: that one waits for a master
// forever, so without this a user's `rosrun ... --help` hangs with no word.
#include <cstdio>
#include <cstring>

namespace spatial_change_detection
{
/// Prints the usage and returns true when argv (after ros::init took the remappings) asks for help.
inline bool printedHelp(int argc, char** argv, const char* package, const char* node, const char* summary)
{
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "--help") == 0)
    {
      std::printf("usage: rosrun %s %s [name:=new_name] [_param:=value] [__name:=node_name]\n%s\n"
                  "A ROS node: it needs a ROS master (roscore). Parameters, topics and services:\n"
                  "$(rospack find %s)/README.md\n",
                  package, node, summary, package);
      return true;
    }
  }
  return false;
}
}  // namespace spatial_change_detection
