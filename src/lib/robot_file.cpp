#include "lamarck_core/robot_file.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lamarck {

namespace {

int moduleTypeFrom(const YAML::Node& node, std::size_t index) {
  const auto text = node.as<std::string>();
  for (int t = 0; t < 3; ++t) {
    if (text == moduleTypeName(static_cast<ModuleType>(t))) {
      return t;
    }
  }
  try {
    return node.as<int>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error("robot file: module " + std::to_string(index) + " has unknown type '" + text +
                             "' (core, brick or hinge)");
  }
}

int slotFrom(const YAML::Node& node, int parent_type, std::size_t index) {
  const auto text = node.as<std::string>();
  if (parent_type >= 0 && parent_type < 3) {
    const auto type = static_cast<ModuleType>(parent_type);
    for (int s = 0; s < slotCount(type); ++s) {
      if (text == slotName(type, s)) {
        return s;
      }
    }
  }
  try {
    return node.as<int>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error("robot file: module " + std::to_string(index) + " names slot '" + text +
                             "', which its parent does not have");
  }
}

}  // namespace

RobotFile parseRobotFile(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("robot file: not valid YAML: ") + e.what());
  }
  if (!root.IsMap() || !root["body"] || !root["body"].IsSequence()) {
    throw std::runtime_error("robot file: needs a 'body' list of modules");
  }
  RobotFile robot;
  try {
    if (root["name"]) {
      robot.name = root["name"].as<std::string>();
    }
    const YAML::Node body = root["body"];
    for (std::size_t i = 0; i < body.size(); ++i) {
      const YAML::Node m = body[i];
      if (!m.IsMap() || !m["type"]) {
        throw std::runtime_error("robot file: module " + std::to_string(i) + " needs a type");
      }
      ModuleSpec spec;
      spec.type = moduleTypeFrom(m["type"], i);
      spec.parent = m["parent"] ? m["parent"].as<int>() : -1;
      const int degrees = m["rotation"] ? m["rotation"].as<int>() : 0;
      if (degrees != 0 && degrees != 90) {
        throw std::runtime_error("robot file: module " + std::to_string(i) + " has rotation " +
                                 std::to_string(degrees) + " (0 or 90 degrees)");
      }
      spec.rotation = degrees / 90;
      if (m["slot"]) {
        const int parent_type = (spec.parent >= 0 && static_cast<std::size_t>(spec.parent) < body.size() &&
                                 body[static_cast<std::size_t>(spec.parent)]["type"])
                                    ? moduleTypeFrom(body[static_cast<std::size_t>(spec.parent)]["type"], i)
                                    : -1;
        spec.slot = slotFrom(m["slot"], parent_type, i);
      }
      robot.modules.push_back(spec);
    }
    if (root["brain"]) {
      robot.brain = root["brain"].as<std::vector<double>>();
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("robot file: ") + e.what());
  }
  return robot;
}

RobotFile loadRobotFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot read robot file " + path);
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parseRobotFile(text.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

std::string robotFileToYaml(const RobotFile& robot) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << robot.name;
  out << YAML::Key << "body" << YAML::Value << YAML::BeginSeq;
  for (const ModuleSpec& m : robot.modules) {
    out << YAML::Flow << YAML::BeginMap;
    const bool known = m.type >= 0 && m.type < 3;
    out << YAML::Key << "type" << YAML::Value;
    if (known) {
      out << moduleTypeName(static_cast<ModuleType>(m.type));
    } else {
      out << m.type;
    }
    if (m.parent >= 0) {
      out << YAML::Key << "parent" << YAML::Value << m.parent;
      const ModuleSpec& parent = robot.modules.at(static_cast<std::size_t>(m.parent));
      out << YAML::Key << "slot" << YAML::Value;
      if (parent.type >= 0 && parent.type < 3 && m.slot >= 0 &&
          m.slot < slotCount(static_cast<ModuleType>(parent.type))) {
        out << slotName(static_cast<ModuleType>(parent.type), m.slot);
      } else {
        out << m.slot;
      }
      out << YAML::Key << "rotation" << YAML::Value << m.rotation * 90;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "brain" << YAML::Value << YAML::Flow << robot.brain;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace lamarck
