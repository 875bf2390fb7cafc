// What the suite's commands share: --help for its ROS nodes, whose settings are parameters
// rather than options (a node asked for help prints its usage and exits before it looks for a
// ROS master), and writing a command's text to a file or to standard output.
#pragma once

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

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

/// Throws std::runtime_error when `path` names an existing file and `replace` (a command's
/// --force) is not given: a command's output never replaces a file by accident.
inline void refuseToReplace(const std::string& path, bool replace) {
  if (!path.empty() && !replace && std::filesystem::exists(path)) {
    throw std::runtime_error(path + " exists (--force replaces it)");
  }
}

/// Writes `text` to the file `path`, or to standard output when `path` is empty (so that a
/// launch file can take it, e.g. as robot_description). Returns whether it went to a file; throws
/// std::runtime_error when the file cannot be written.
inline bool writeToFileOrStdout(const std::string& text, const std::string& path) {
  if (path.empty()) {
    std::cout << text;
    return false;
  }
  std::ofstream out(path);
  out << text;
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
  return true;
}

}  // namespace lamarck_conversions
