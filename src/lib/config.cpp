#include "lamarck_core/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "yaml_values.hpp"

namespace lamarck {

namespace {

/// The keys of one environment, in the order of the documentation (a Section reads them, a
/// Writer writes them).
template <typename Visitor>
void visitEnvironment(Visitor& s, EnvironmentConfig& e) {
  s.read("kind", e.kind);
  s.read("friction", e.friction);
  s.read("seed", e.seed);
  s.read("amplitude", e.amplitude);
  s.read("feature_size", e.feature_size);
  s.read("size", e.size);
  s.read("resolution", e.resolution);
  s.read("angle", e.angle);
  s.read("direction", e.direction);
}

/// Which file and line each key of a merged configuration came from (dotted key -> path, line),
/// for errors: a key merged from another file into its base is a new node without a line.
struct Origins {
  std::string top;  ///< the file that was loaded: its lines need no file name
  std::map<std::string, std::string> files;
  std::map<std::string, std::string> lines;
};

/// The entry of `table` for a dotted key or, failing that, for the nearest key that holds it
/// ("evolution.environments[1].angle" is in the file of "evolution.environments").
const std::string* entryFor(const std::map<std::string, std::string>& table, std::string dotted) {
  while (!dotted.empty()) {
    const auto it = table.find(dotted);
    if (it != table.end()) {
      return &it->second;
    }
    const std::size_t cut = dotted.find_last_of(".[");
    dotted = cut == std::string::npos ? "" : dotted.substr(0, cut);
  }
  return nullptr;
}

/// "line N" of a key's node (its own line, else the one noted when its file was read), with its
/// file when that is not the file loaded; "" when neither is known.
std::string whereIs(const std::string& dotted, const YAML::Node& node, const Origins* origins) {
  std::string line = node ? yaml_values::lineOf(node) : "";
  if (origins == nullptr) {
    return line;
  }
  if (line.empty()) {
    const auto it = origins->lines.find(dotted);
    line = it == origins->lines.end() ? "" : it->second;
  }
  const std::string* file = entryFor(origins->files, dotted);
  if (file != nullptr && *file != origins->top) {
    line += (line.empty() ? "in " : " of ") + *file;
  }
  return line;
}

/// The node of a dotted key such as "task.duration" or "evolution.environments[1].angle";
/// an invalid node when the text does not hold it.
YAML::Node nodeOfKey(const YAML::Node& root, const std::string& dotted) {
  // Rebound with reset(), never assigned: assigning a Node would overwrite the tree's value.
  YAML::Node node;
  node.reset(root);
  std::istringstream parts(dotted);
  for (std::string part; std::getline(parts, part, '.');) {
    const std::size_t bracket = part.find('[');
    const std::string name = part.substr(0, bracket);
    const YAML::Node& map = node;
    if (!map.IsMap() || !map[name]) {
      return YAML::Node(YAML::NodeType::Undefined);
    }
    node.reset(map[name]);
    if (bracket != std::string::npos) {
      const std::size_t index = std::stoul(part.substr(bracket + 1));
      const YAML::Node& list = node;
      if (!list.IsSequence() || index >= list.size()) {
        return YAML::Node(YAML::NodeType::Undefined);
      }
      node.reset(list[index]);
    }
  }
  return node;
}

/// Reads the keys of one YAML map into fields, remembering which keys it consumed so that
/// unknown keys can be reported.
class Section {
 public:
  Section(const YAML::Node& node, std::string path, const Origins* origins = nullptr)
      : node_(node), path_(std::move(path)), origins_(origins) {
    if (node_ && !node_.IsMap()) {
      throw std::runtime_error("config: '" + path_ + "' (" + where(path_, node_) + ") must be a map, not " +
                               yaml_values::describe(node_));
    }
  }

  template <typename T>
  void read(const std::string& key, T& value) {
    used_.push_back(key);
    if (!node_ || !node_[key]) {
      return;
    }
    const YAML::Node item = node_[key];
    if constexpr (std::is_enum_v<T>) {
      const auto word = yaml_values::valueAs<std::string>(item, "config", name(key), at(key));
      if (!enumFromName(word, value)) {
        throw std::runtime_error("config: '" + name(key) + "' (" + at(key) + ") is '" + word + "'; it must be " +
                                 enumChoices<T>());
      }
    } else {
      value = yaml_values::valueAs<T>(item, "config", name(key), at(key));
    }
  }

  void read(const std::string& key, std::vector<Vec2>& value) {
    used_.push_back(key);
    if (!node_ || !node_[key]) {
      return;
    }
    const YAML::Node list = node_[key];
    if (!list.IsSequence()) {
      throw std::runtime_error("config: '" + name(key) + "' (" + at(key) + ") must be a list of [x, y] pairs, not " +
                               yaml_values::describe(list));
    }
    value.clear();
    for (const auto& item : list) {
      if (!item.IsSequence() || item.size() != 2) {
        throw std::runtime_error("config: '" + name(key) + "' (" + at(key) + ") must be a list of [x, y] pairs");
      }
      value.push_back(Vec2{yaml_values::valueAs<double>(item[0], "config", name(key) + " x", at(key)),
                           yaml_values::valueAs<double>(item[1], "config", name(key) + " y", at(key))});
    }
  }

  void read(const std::string& key, std::vector<EnvironmentConfig>& value) {
    used_.push_back(key);
    if (!node_ || !node_[key]) {
      return;
    }
    const YAML::Node list = node_[key];
    if (!list.IsSequence()) {
      throw std::runtime_error("config: '" + name(key) + "' (" + at(key) + ") must be a list of environments, not " +
                               yaml_values::describe(list));
    }
    value.clear();
    for (std::size_t k = 0; k < list.size(); ++k) {
      Section item(list[k], name(key) + "[" + std::to_string(k) + "]", origins_);
      EnvironmentConfig environment;
      visitEnvironment(item, environment);
      item.finish();
      value.push_back(environment);
    }
  }

  Section child(const std::string& key) {
    used_.push_back(key);
    return Section(node_ ? node_[key] : YAML::Node(), name(key), origins_);
  }

  void finish() const {
    if (!node_) {
      return;
    }
    for (const auto& item : node_) {
      const auto key = item.first.as<std::string>();
      if (std::find(used_.begin(), used_.end(), key) == used_.end()) {
        throw std::runtime_error("config: unknown key '" + name(key) + "' (" + where(name(key), item.first) +
                                 "); valid keys: " + yaml_values::listWords(used_));
      }
    }
  }

 private:
  std::string name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string at(const std::string& key) const { return where(name(key), node_[key]); }

  std::string where(const std::string& dotted, const YAML::Node& node) const {
    const std::string line = whereIs(dotted, node, origins_);
    return line.empty() ? "no line" : line;
  }

  YAML::Node node_;
  std::string path_;
  const Origins* origins_;
  std::vector<std::string> used_;  ///< in the order read: the order of the documentation
};

template <typename Visitor>
void visitConfig(Config& c, Visitor&& section_of) {
  {
    auto s = section_of("robot");
    auto& r = c.robot;
    s.read("max_modules", r.max_modules);
    s.read("core_size", r.core_size);
    s.read("core_mass", r.core_mass);
    s.read("core_slot_offset", r.core_slot_offset);
    s.read("brick_size", r.brick_size);
    s.read("brick_mass", r.brick_mass);
    s.read("brick_slot_offset", r.brick_slot_offset);
    s.read("hinge_frame_size", r.hinge_frame_size);
    s.read("hinge_frame_mass", r.hinge_frame_mass);
    s.read("hinge_frame_offset", r.hinge_frame_offset);
    s.read("hinge_servo1_size", r.hinge_servo1_size);
    s.read("hinge_servo1_mass", r.hinge_servo1_mass);
    s.read("hinge_servo2_size", r.hinge_servo2_size);
    s.read("hinge_servo2_mass", r.hinge_servo2_mass);
    s.read("hinge_servo_offset", r.hinge_servo_offset);
    s.read("hinge_joint_offset", r.hinge_joint_offset);
    s.read("hinge_range", r.hinge_range);
    s.read("hinge_effort", r.hinge_effort);
    s.read("hinge_velocity", r.hinge_velocity);
    s.read("root_body_mass", r.root_body_mass);
    s.read("root_body_density", r.root_body_density);
    s.read("inertia", r.inertia);
    s.finish();
  }
  {
    auto s = section_of("physics");
    auto& p = c.physics;
    s.read("timestep", p.timestep);
    s.read("integrator", p.integrator);
    s.read("armature", p.armature);
    s.read("kp", p.kp);
    s.read("kv", p.kv);
    s.read("friction", p.friction);
    s.read("actuator_force_limited", p.actuator_force_limited);
    s.read("gravity", p.gravity);
    s.read("ground_size", p.ground_size);
    s.finish();
  }
  {
    auto s = section_of("environment");
    visitEnvironment(s, c.environment);
    s.finish();
  }
  {
    auto s = section_of("cpg");
    s.read("initial_state", c.cpg.initial_state);
    s.read("neighbour_distance", c.cpg.neighbour_distance);
    s.read("output", c.cpg.output);
    s.read("output_limit", c.cpg.output_limit);
    s.read("stacked_hinges", c.cpg.stacked_hinges);
    s.finish();
  }
  {
    auto s = section_of("task");
    auto& t = c.task;
    s.read("kind", t.kind);
    s.read("duration", t.duration);
    s.read("control_rate", t.control_rate);
    s.read("sample_rate", t.sample_rate);
    s.read("targets", t.targets);
    s.read("target_tolerance", t.target_tolerance);
    s.read("path_penalty", t.path_penalty);
    s.read("steering_exponent", t.steering_exponent);
    s.read("steering", t.steering);
    s.read("control_timing", t.control_timing);
    s.read("heading", t.heading);
    s.read("lateral_penalty", t.lateral_penalty);
    s.finish();
  }
  {
    auto s = section_of("brain");
    s.read("grid_size", c.brain.grid_size);
    s.read("init_sigma", c.brain.init_sigma);
    s.read("mutation_probability", c.brain.mutation_probability);
    s.read("mutation_sigma", c.brain.mutation_sigma);
    s.finish();
  }
  {
    auto s = section_of("cppn");
    auto& n = c.cppn;
    s.read("add_link_prob", n.add_link_prob);
    s.read("remove_link_prob", n.remove_link_prob);
    s.read("add_neuron_prob", n.add_neuron_prob);
    s.read("mutate_weights_prob", n.mutate_weights_prob);
    s.read("max_weight", n.max_weight);
    s.read("weight_mutation_max_power", n.weight_mutation_max_power);
    s.read("weight_replacement_max_power", n.weight_replacement_max_power);
    s.read("mutate_activation_prob", n.mutate_activation_prob);
    s.read("weight_replacement_rate", n.weight_replacement_rate);
    s.read("severe_mutation_prob", n.severe_mutation_prob);
    s.read("min_activation_slope", n.min_activation_slope);
    s.read("max_activation_slope", n.max_activation_slope);
    s.read("mutate_slope_prob", n.mutate_slope_prob);
    s.read("slope_mutation_max_power", n.slope_mutation_max_power);
    s.read("mutation_operator", n.mutation_operator);
    s.read("bias_input", n.bias_input);
    s.read("initial_mutations", n.initial_mutations);
    s.read("crossover", n.crossover);
    s.read("output_choice", n.output_choice);
    s.read("core_slot_order", n.core_slot_order);
    s.finish();
  }
  {
    auto s = section_of("revde");
    auto& r = c.revde;
    s.read("population", r.population);
    s.read("initial_sigma", r.initial_sigma);
    s.read("scaling_factor", r.scaling_factor);
    s.read("crossover_rate", r.crossover_rate);
    s.read("iterations", r.iterations);
    s.read("triples", r.triples);
    s.read("force_one_dimension", r.force_one_dimension);
    s.finish();
  }
  {
    auto s = section_of("evolution");
    auto& e = c.evolution;
    s.read("population", e.population);
    s.read("offspring", e.offspring);
    s.read("generations", e.generations);
    s.read("tournament_size", e.tournament_size);
    s.read("distinct_parents", e.distinct_parents);
    s.read("crossover_probability", e.crossover_probability);
    s.read("mutation_probability", e.mutation_probability);
    s.read("brain_parent", e.brain_parent);
    s.read("darwinian_initial_write_back", e.darwinian_initial_write_back);
    s.read("inheritance", e.inheritance);
    s.read("inheritance_amount", e.inheritance_amount);
    s.read("inheritance_twin", e.inheritance_twin);
    s.read("environment_schedule", e.environment_schedule);
    s.read("environment_period", e.environment_period);
    s.read("environments", e.environments);
    s.read("survivors_in_new_environment", e.survivors_in_new_environment);
    s.finish();
  }
  {
    auto s = section_of("recording");
    s.read("motion_rate", c.recording.motion_rate);
    s.finish();
  }
}

Config fromNode(const YAML::Node& root, const Origins* origins = nullptr) {
  const YAML::Node& top_node = root;
  if (top_node.IsMap() && top_node["physics"] && top_node["physics"].IsMap() &&
      top_node["physics"]["ground_friction"]) {
    throw std::runtime_error("config: 'physics.ground_friction' (" +
                             yaml_values::lineOf(top_node["physics"]["ground_friction"]) +
                             ") is now 'environment.friction'");
  }
  Config c;
  Section top(root, "", origins);
  visitConfig(c, [&top](const std::string& key) { return top.child(key); });
  top.finish();
  try {
    validateConfig(c);
  } catch (const ConfigValueError& e) {
    // The value's line; a key the text leaves out holds its default.
    const YAML::Node node = nodeOfKey(root, e.key());
    const std::string line = node.IsDefined() ? whereIs(e.key(), node, origins) : "";
    const std::string where = node.IsDefined() ? (line.empty() ? "" : " (" + line + ")") : " (the default)";
    throw std::runtime_error("config: " + e.key() + (e.value().empty() ? "" : ": " + e.value()) + where + " " +
                             e.rule());
  }
  return c;
}

}  // namespace

Config parseConfig(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("config: not valid YAML: ") + e.what());
  }
  if (root.IsNull()) {
    root = YAML::Node(YAML::NodeType::Map);
  }
  return fromNode(root);
}

namespace {

/// Notes `file` as the origin of every key under `node` (dotted, below `prefix`).
void noteOrigins(const YAML::Node& node, const std::string& prefix, const std::string& file, Origins& origins) {
  for (const auto& item : node) {
    const auto key = prefix + item.first.as<std::string>();
    origins.files[key] = file;
    origins.lines[key] = yaml_values::lineOf(item.first);
    if (item.second.IsMap()) {
      noteOrigins(item.second, key + ".", file, origins);
    }
  }
}

/// Copies `overrides` onto `base`, descending into maps; other values are replaced (the nodes
/// themselves, which keep their lines for error messages).
void mergeInto(YAML::Node base, const YAML::Node& overrides) {
  for (const auto& item : overrides) {
    const auto key = item.first.as<std::string>();
    if (item.second.IsMap() && base[key] && base[key].IsMap()) {
      mergeInto(base[key], item.second);
    } else {
      base[key] = item.second;
    }
  }
}

/// Loads a file and, when it names a `base` file (relative to itself), that file beneath it.
/// `named_by` says which file's `base` named this one ("" for the file loaded).
YAML::Node loadMerged(const std::string& path, int depth, Origins& origins, const std::string& named_by) {
  if (depth > 8) {
    throw std::runtime_error(named_by + ": 'base' files nest too deeply at " + path);
  }
  std::ifstream in(path);
  if (!in) {
    const std::string reason = std::strerror(errno);
    throw std::runtime_error(named_by.empty() ? "cannot read the configuration file " + path + ": " + reason
                                              : named_by + ", which cannot be read (" + path + ": " + reason + ")");
  }
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": config: not valid YAML: " + e.what());
  }
  if (root.IsNull()) {
    root = YAML::Node(YAML::NodeType::Map);
  }
  if (!root.IsMap()) {
    throw std::runtime_error(path + ": config: the top level must be a map");
  }
  if (!root["base"]) {
    noteOrigins(root, "", path, origins);
    return root;
  }
  const auto base_name = yaml_values::valueAs<std::string>(root["base"], path + ": config", "base");
  if (base_name.empty()) {
    throw std::runtime_error(path + ": config: 'base' (" + yaml_values::lineOf(root["base"]) + ") names no file");
  }
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string named = path + ": 'base' (" + yaml_values::lineOf(root["base"]) + ") names " + base_name;
  YAML::Node merged = loadMerged(base_name.front() == '/' ? base_name : dir + base_name, depth + 1, origins, named);
  root.remove("base");
  noteOrigins(root, "", path, origins);
  mergeInto(merged, root);
  return merged;
}

}  // namespace

Config loadConfig(const std::string& path) {
  Origins origins{path, {}, {}};
  const YAML::Node root = loadMerged(path, 0, origins, "");
  try {
    return fromNode(root, &origins);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

namespace {

/// Writes the fields that visitConfig reads, with the same names.
class Writer {
 public:
  /// A disabled writer writes nothing (a section left out).
  Writer(YAML::Emitter& out, bool enabled) : out_(out), enabled_(enabled) {}
  template <typename T>
  void read(const std::string& key, T& value) {
    if (enabled_) {
      if constexpr (std::is_enum_v<T>) {
        out_ << YAML::Key << key << YAML::Value << enumName(value);
      } else {
        out_ << YAML::Key << key << YAML::Value << value;
      }
    }
  }
  void read(const std::string& key, std::array<double, 3>& value) {
    if (!enabled_) {
      return;
    }
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << value[0] << value[1] << value[2]
         << YAML::EndSeq;
  }
  void read(const std::string& key, std::vector<Vec2>& value) {
    if (!enabled_) {
      return;
    }
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (const Vec2& p : value) {
      out_ << YAML::Flow << YAML::BeginSeq << p.x << p.y << YAML::EndSeq;
    }
    out_ << YAML::EndSeq;
  }
  void read(const std::string& key, std::vector<EnvironmentConfig>& value) {
    if (!enabled_) {
      return;
    }
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (EnvironmentConfig& e : value) {
      out_ << YAML::BeginMap;
      Writer item(out_, true);
      visitEnvironment(item, e);
      item.finish();
    }
    out_ << YAML::EndSeq;
  }
  void finish() {
    if (enabled_) {
      out_ << YAML::EndMap;
    }
  }

 private:
  YAML::Emitter& out_;
  bool enabled_;
};

/// The configuration as YAML text, with only the sections `keep` accepts.
template <typename Keep>
std::string sectionsToYaml(const Config& config, Keep&& keep) {
  Config copy = config;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  visitConfig(copy, [&out, &keep](const std::string& key) {
    const bool enabled = keep(key);
    if (enabled) {
      out << YAML::Key << key << YAML::Value << YAML::BeginMap;
    }
    return Writer(out, enabled);
  });
  out << YAML::EndMap;
  return out.c_str();
}

/// The sections that decide what a simulation or a learning computes.
bool isSimulationSection(const std::string& key) {
  return key == "robot" || key == "physics" || key == "environment" || key == "cpg" || key == "revde";
}

}  // namespace

std::string configToYaml(const Config& config) {
  return sectionsToYaml(config, [](const std::string&) { return true; });
}

std::string simulationSettingsYaml(const Config& config) { return sectionsToYaml(config, isSimulationSection); }

Config parseRecordedConfig(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("config: not valid YAML: ") + e.what());
  }
  if (root.IsMap()) {
    root.remove("threads");
    for (const auto& [section, key] : {std::pair<const char*, const char*>{"evolution", "max_in_flight"},
                                       std::pair<const char*, const char*>{"cppn", "overall_mutation_rate"}}) {
      if (root[section] && root[section].IsMap()) {
        root[section].remove(key);
      }
    }
    // Before environments, the ground's friction was a physics key.
    if (root["physics"] && root["physics"].IsMap() && root["physics"]["ground_friction"]) {
      const YAML::Node friction = root["physics"]["ground_friction"];
      root["physics"].remove("ground_friction");
      if (!root["environment"]) {
        root["environment"] = YAML::Node(YAML::NodeType::Map);
      }
      if (root["environment"].IsMap() && !root["environment"]["friction"]) {
        root["environment"]["friction"] = friction;
      }
    }
  }
  return parseConfig(YAML::Dump(root));
}

Config configFromSimulationSettings(const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("settings: not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) {
    throw std::runtime_error("settings: the top level must be a map of sections");
  }
  for (const auto& item : root) {
    const auto key = item.first.as<std::string>();
    if (!isSimulationSection(key)) {
      throw std::runtime_error("settings: '" + key +
                               "' is not a simulation section (robot, physics, environment, cpg, revde)");
    }
  }
  return fromNode(root);
}

std::string settingsDigest(const std::string& text) {
  // FNV-1a, 64 bits: a fingerprint to tell settings apart, not a defence against forgery.
  std::uint64_t hash = 14695981039346656037ULL;
  for (const unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  std::ostringstream out;
  out << std::hex << std::setw(16) << std::setfill('0') << hash;
  return out.str();
}

}  // namespace lamarck
