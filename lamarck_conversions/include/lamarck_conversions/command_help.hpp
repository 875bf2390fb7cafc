// --help for the suite's ROS nodes, whose settings are parameters rather than options: a node
// asked for help prints its usage and exits before it looks for a ROS master.
#pragma once

#include <cstring>
#include <iostream>

namespace lamarck_conversions {

/// True (after printing `usage` to standard output) when the command line asks for help.
inline bool printHelpIfAsked(int argc, char** argv, const char* usage) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::cout << usage;
      return true;
    }
  }
  return false;
}

}  // namespace lamarck_conversions
