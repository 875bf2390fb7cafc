// ted TREE_A TREE_B
// ted --body A.yaml B.yaml [--labels type_rotation | type_rotation_slot | revolve2]
//
// Exact ordered tree edit distance with unit costs between two trees in APTED's bracket
// notation ({a{b}{c}}: a label, then the children in order), or between the bodies of two robot
// files. Prints both trees and, as the last line, the distance.
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>

#include "lamarck_core/robot_file.hpp"
#include "lamarck_core/tree_edit_distance.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Tree edit distance between two trees (bracket notation) or two robot bodies"};
  std::vector<std::string> trees;
  std::vector<std::string> bodies;
  std::string labels = "type_rotation";
  app.add_option("trees", trees, "two trees in bracket notation, e.g. '{core{hinge}{brick}}'")->expected(2);
  app.add_option("--body", bodies, "two robot files instead of trees")->expected(2);
  app.add_option("--labels", labels,
                 "labels of a body's nodes: type_rotation (default), type_rotation_slot, or revolve2 (the authors' "
                 "trees: type only, empty slots as leaves)");
  CLI11_PARSE(app, argc, argv);
  const std::map<std::string, lamarck::BodyTreeLabels> label_modes{
      {"type_rotation", lamarck::BodyTreeLabels::kTypeAndRotation},
      {"type_rotation_slot", lamarck::BodyTreeLabels::kTypeRotationAndSlot},
      {"revolve2", lamarck::BodyTreeLabels::kRevolve2WithEmptySlots}};
  try {
    if (trees.empty() == bodies.empty()) {
      throw std::invalid_argument("give either two trees or --body with two robot files");
    }
    std::vector<lamarck::LabelledTree> parsed;
    if (!bodies.empty()) {
      const auto mode = label_modes.find(labels);
      if (mode == label_modes.end()) {
        throw std::invalid_argument("--labels must be type_rotation, type_rotation_slot or revolve2");
      }
      for (const std::string& path : bodies) {
        const lamarck::RobotFile robot = lamarck::loadRobotFile(path);
        // The file's own module count bounds the body; development's limit does not apply here.
        const lamarck::Body body = lamarck::Body::fromSpecs(robot.modules, static_cast<int>(robot.modules.size()));
        parsed.push_back(lamarck::bodyTree(body, mode->second));
      }
    } else {
      for (const std::string& text : trees) {
        parsed.push_back(lamarck::parseBracketTree(text));
      }
    }
    std::cout << "a: " << lamarck::toBracket(parsed[0]) << "\n";
    std::cout << "b: " << lamarck::toBracket(parsed[1]) << "\n";
    std::cout << lamarck::treeEditDistance(parsed[0], parsed[1]) << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "ted: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
