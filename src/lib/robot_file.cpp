#include "lamarck_core/robot_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "yaml_values.hpp"

namespace lamarck {

namespace {

constexpr const char* kWhat = "robot file";

/// Refuses keys of `map` that are not in `valid`, naming the key, its line and the valid ones.
void requireKnownKeys(const YAML::Node& map, const std::vector<std::string>& valid, const std::string& where) {
  for (const auto& item : map) {
    const auto key = yaml_values::valueAs<std::string>(item.first, kWhat, "a key " + where);
    if (std::find(valid.begin(), valid.end(), key) == valid.end()) {
      throw std::runtime_error(std::string(kWhat) + ": unknown key '" + key + "' " + where + " (" +
                               yaml_values::lineOf(item.first) + "); valid keys: " + yaml_values::listWords(valid));
    }
  }
}

/// A module type by name (core, brick, hinge) or by number.
int moduleTypeFrom(const YAML::Node& node, const std::string& key) {
  const auto text = yaml_values::valueAs<std::string>(node, kWhat, key);
  for (int t = 0; t < 3; ++t) {
    if (text == moduleTypeName(static_cast<ModuleType>(t))) {
      return t;
    }
  }
  try {
    return node.as<int>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(std::string(kWhat) + ": '" + key + "' (" + yaml_values::lineOf(node) +
                             ") is the unknown type '" + text + "' (core, brick or hinge)");
  }
}

/// A slot by its name on the parent's type or by number.
int slotFrom(const YAML::Node& node, int parent_type, const std::string& key) {
  const auto text = yaml_values::valueAs<std::string>(node, kWhat, key);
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
    throw std::runtime_error(std::string(kWhat) + ": '" + key + "' (" + yaml_values::lineOf(node) + ") names slot '" +
                             text + "', which its parent does not have");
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
  requireKnownKeys(root, {"name", "body", "brain"}, "at the top level");
  RobotFile robot;
  if (root["name"]) {
    robot.name = yaml_values::valueAs<std::string>(root["name"], kWhat, "name");
  }
  const YAML::Node body = root["body"];
  for (std::size_t i = 0; i < body.size(); ++i) {
    const YAML::Node m = body[i];
    const std::string module = "body[" + std::to_string(i) + "]";
    if (!m.IsMap() || !m["type"]) {
      throw std::runtime_error("robot file: module " + std::to_string(i) + " (" + yaml_values::lineOf(m) +
                               ") needs a type");
    }
    requireKnownKeys(m, {"type", "parent", "slot", "rotation"}, "in module " + std::to_string(i));
    ModuleSpec spec;
    spec.type = moduleTypeFrom(m["type"], module + ".type");
    spec.parent = m["parent"] ? yaml_values::valueAs<int>(m["parent"], kWhat, module + ".parent") : -1;
    const int degrees = m["rotation"] ? yaml_values::valueAs<int>(m["rotation"], kWhat, module + ".rotation") : 0;
    if (degrees != 0 && degrees != 90) {
      throw std::runtime_error("robot file: module " + std::to_string(i) + " (" + yaml_values::lineOf(m["rotation"]) +
                               ") has rotation " + std::to_string(degrees) + " (0 or 90 degrees)");
    }
    spec.rotation = degrees / 90;
    if (m["slot"]) {
      const bool parent_listed = spec.parent >= 0 && static_cast<std::size_t>(spec.parent) < body.size();
      const YAML::Node parent = parent_listed ? body[static_cast<std::size_t>(spec.parent)] : YAML::Node();
      const int parent_type = parent_listed && parent.IsMap() && parent["type"]
                                  ? moduleTypeFrom(parent["type"], "body[" + std::to_string(spec.parent) + "].type")
                                  : -1;
      spec.slot = slotFrom(m["slot"], parent_type, module + ".slot");
    }
    robot.modules.push_back(spec);
  }
  if (root["brain"]) {
    robot.brain = yaml_values::valueAs<std::vector<double>>(root["brain"], kWhat, "brain");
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
