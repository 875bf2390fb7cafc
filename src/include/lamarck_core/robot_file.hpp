// Robot files: a body and the CPG weights of its brain, in YAML (format in the README).
//
//   name: plus
//   body:                      # the core first; parents refer to list indices
//     - {type: core}
//     - {type: hinge, parent: 0, slot: front, rotation: 90}
//   brain: [1.5, -0.3, ...]    # the CPG weight vector, in the layout order of cpg.hpp
#pragma once

#include <string>
#include <vector>

#include "lamarck_core/body.hpp"

namespace lamarck {

struct RobotFile {
  std::string name;
  std::vector<ModuleSpec> modules;
  std::vector<double> brain;
};

/// Throws std::runtime_error naming the file and the entry at fault.
RobotFile loadRobotFile(const std::string& path);
RobotFile parseRobotFile(const std::string& yaml_text);
std::string robotFileToYaml(const RobotFile& robot);

}  // namespace lamarck
