// Tests of robot files (robot_file.hpp): what they read, that they refuse unknown keys and bad
// values with the key, its line and what was expected, and that writing and reading agree.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "lamarck_core/robot_file.hpp"

namespace {

using lamarck::parseRobotFile;
using lamarck::RobotFile;

/// The message of the error that parsing `yaml` raises ("" if it raises none).
std::string parseError(const std::string& yaml) {
  try {
    parseRobotFile(yaml);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kTee =
    "name: tee\n"
    "body:\n"
    "  - {type: core}\n"
    "  - {type: hinge, parent: 0, slot: front, rotation: 90}\n"
    "  - {type: brick, parent: 1, slot: 0}\n"
    "brain: [0.5, -1.25]\n";

}  // namespace

TEST(RobotFile, ReadsNamesSlotsRotationsAndTheBrain) {
  const RobotFile robot = parseRobotFile(kTee);
  EXPECT_EQ(robot.name, "tee");
  ASSERT_EQ(robot.modules.size(), 3U);
  EXPECT_EQ(robot.modules[0].type, static_cast<int>(lamarck::ModuleType::kCore));
  EXPECT_EQ(robot.modules[0].parent, -1);
  EXPECT_EQ(robot.modules[1].type, static_cast<int>(lamarck::ModuleType::kHinge));
  EXPECT_EQ(robot.modules[1].parent, 0);
  EXPECT_EQ(robot.modules[1].slot, 0);  // the core's front
  EXPECT_EQ(robot.modules[1].rotation, 1);
  EXPECT_EQ(robot.modules[2].type, static_cast<int>(lamarck::ModuleType::kBrick));
  EXPECT_EQ(robot.modules[2].rotation, 0);
  EXPECT_EQ(robot.brain, (std::vector<double>{0.5, -1.25}));
}

TEST(RobotFile, WritingAndReadingAgree) {
  const RobotFile robot = parseRobotFile(kTee);
  const RobotFile back = parseRobotFile(lamarck::robotFileToYaml(robot));
  EXPECT_EQ(back.name, robot.name);
  EXPECT_EQ(back.brain, robot.brain);
  ASSERT_EQ(back.modules.size(), robot.modules.size());
  for (std::size_t i = 0; i < robot.modules.size(); ++i) {
    EXPECT_EQ(back.modules[i].type, robot.modules[i].type) << i;
    EXPECT_EQ(back.modules[i].parent, robot.modules[i].parent) << i;
    EXPECT_EQ(back.modules[i].slot, robot.modules[i].slot) << i;
    EXPECT_EQ(back.modules[i].rotation, robot.modules[i].rotation) << i;
  }
}

TEST(RobotFile, AnUnknownKeyIsAnErrorNamingItAndTheValidKeys) {
  EXPECT_EQ(parseError("body:\n  - {type: core}\n  - {type: hinge, parent: 0, slot: front, rotaton: 90}\n"),
            "robot file: unknown key 'rotaton' in module 1 (line 3); valid keys: type, parent, slot and rotation");
  EXPECT_EQ(parseError("name: x\nbrian: [1]\nbody:\n  - {type: core}\n"),
            "robot file: unknown key 'brian' at the top level (line 2); valid keys: name, body and brain");
}

TEST(RobotFile, AValueErrorNamesTheKeyItsLineAndTheTypeExpected) {
  EXPECT_EQ(parseError("body:\n  - {type: core}\n  - {type: brick, parent: zero, slot: front}\n"),
            "robot file: 'body[1].parent' (line 3) must be an integer, not 'zero'");
  EXPECT_EQ(parseError("body:\n  - {type: core}\n  - type: brick\n    parent: 0\n    rotation: [90]\n"),
            "robot file: 'body[1].rotation' (line 5) must be an integer, not a list of 1");
  EXPECT_EQ(parseError("body:\n  - {type: core}\nbrain: [1, x]\n"),
            "robot file: 'brain' (line 3) must be a list of numbers, not a list of 2");
  EXPECT_EQ(parseError("body:\n  - {type: wheel}\n"),
            "robot file: 'body[0].type' (line 2) is the unknown type 'wheel' (core, brick or hinge)");
  EXPECT_EQ(parseError("body:\n  - {type: core}\n  - {type: brick, parent: 0, slot: top}\n"),
            "robot file: 'body[1].slot' (line 3) names slot 'top', which its parent does not have");
  EXPECT_EQ(parseError("body:\n  - {type: core}\n  - {type: brick, parent: 0, slot: front, rotation: 45}\n"),
            "robot file: module 1 (line 3) has rotation 45 (0 or 90 degrees)");
}

TEST(RobotFile, AFileWithoutABodyOrWithAModuleWithoutATypeIsRefused) {
  EXPECT_EQ(parseError("name: nobody\n"), "robot file: needs a 'body' list of modules");
  EXPECT_EQ(parseError("body:\n  - {parent: 0}\n"), "robot file: module 0 (line 2) needs a type");
  EXPECT_NE(parseError("body: [").find("not valid YAML"), std::string::npos);
}

TEST(RobotFile, TheShippedRobotsAreValid) {
  for (const char* name : {"plus", "snake", "spider", "tee"}) {
    const RobotFile robot = lamarck::loadRobotFile(std::string(LAMARCK_CONFIG_DIR) + "/robots/" + name + ".yaml");
    EXPECT_FALSE(robot.modules.empty()) << name;
  }
  try {
    lamarck::loadRobotFile("/nonexistent/robot.yaml");
    FAIL() << "a missing file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read robot file /nonexistent/robot.yaml");
  }
}
