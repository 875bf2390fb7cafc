// The ranges of the configuration's values: validateConfig, validateTask, validateEnvironment.
// Each rule names one key and its value, so that a file reader can point at the line.
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "lamarck_core/config.hpp"

namespace lamarck {

ConfigValueError::ConfigValueError(const std::string& key, const std::string& value, const std::string& rule)
    : std::runtime_error("config: " + key + (value.empty() ? " " : ": " + value + " ") + rule),
      key_(key),
      value_(value),
      rule_(rule) {}

namespace {

std::string valueText(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}
std::string valueText(int value) { return std::to_string(value); }
std::string valueText(const std::string& word) { return word; }
std::string valueText(const Vec2& p) { return "[" + valueText(p.x) + ", " + valueText(p.y) + "]"; }
template <typename List>
std::string listText(const List& items) {
  std::string text;
  for (const auto& item : items) {
    text += (text.empty() ? "" : ", ") + valueText(item);
  }
  return "[" + text + "]";
}
std::string valueText(const std::array<double, 3>& values) { return listText(values); }
std::string valueText(const std::vector<std::string>& words) { return listText(words); }
std::string countText(std::size_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

/// Throws ConfigValueError for `key` holding `value` unless `ok`.
template <typename T>
void require(bool ok, const std::string& key, const T& value, const std::string& rule) {
  if (!ok) {
    throw ConfigValueError(key, valueText(value), rule);
  }
}

/// Throws ConfigValueError for a rule about a whole section or list (no single value).
void requireOf(bool ok, const std::string& key, const std::string& what, const std::string& rule) {
  if (!ok) {
    throw ConfigValueError(key, what, rule);
  }
}

bool finiteIn(double x, double low, double high) { return std::isfinite(x) && x >= low && x <= high; }

}  // namespace

void validateTask(const TaskConfig& t) {
  require(std::isfinite(t.duration) && t.duration > 0.0 && t.duration <= 3600.0, "task.duration", t.duration,
          "must be in (0, 3600] s");
  require(std::isfinite(t.control_rate) && t.control_rate > 0.0 && t.control_rate <= 1000.0, "task.control_rate",
          t.control_rate, "must be in (0, 1000] Hz");
  require(std::isfinite(t.sample_rate) && t.sample_rate > 0.0 && t.sample_rate <= 1000.0, "task.sample_rate",
          t.sample_rate, "must be in (0, 1000] Hz");
  requireOf(!t.targets.empty() && t.targets.size() <= 100, "task.targets", countText(t.targets.size(), "target"),
            "must list 1 to 100 targets");
  for (const Vec2& p : t.targets) {
    require(std::isfinite(p.x) && std::isfinite(p.y), "task.targets", p, "must be finite");
  }
  require(std::isfinite(t.target_tolerance) && t.target_tolerance > 0.0, "task.target_tolerance", t.target_tolerance,
          "must be positive");
  require(std::isfinite(t.path_penalty) && t.path_penalty >= 0.0, "task.path_penalty", t.path_penalty,
          "must be non-negative");
  require(std::isfinite(t.steering_exponent) && t.steering_exponent >= 0.0, "task.steering_exponent",
          t.steering_exponent, "must be non-negative");
  require(std::isfinite(t.heading), "task.heading", t.heading, "must be finite");
  require(std::isfinite(t.lateral_penalty) && t.lateral_penalty >= 0.0, "task.lateral_penalty", t.lateral_penalty,
          "must be non-negative");
}

void validateEnvironment(const EnvironmentConfig& e, const std::string& key) {
  for (double f : e.friction) {
    require(std::isfinite(f) && f >= 0.0, key + ".friction", e.friction, "must be finite and non-negative");
  }
  require(std::isfinite(e.amplitude) && e.amplitude > 0.0 && e.amplitude <= 1.0, key + ".amplitude", e.amplitude,
          "must be in (0, 1] m (for no bumps: kind flat)");
  require(std::isfinite(e.size) && e.size > 0.0 && e.size <= 100.0, key + ".size", e.size, "must be in (0, 100] m");
  require(std::isfinite(e.feature_size) && e.feature_size > 0.0 && e.feature_size <= e.size, key + ".feature_size",
          e.feature_size, "must be positive and at most " + key + ".size (" + valueText(e.size) + ")");
  require(std::isfinite(e.resolution) && e.resolution > 0.0, key + ".resolution", e.resolution, "must be positive");
  const double samples = e.size / e.resolution + 1.0;
  require(samples >= 3.0 && samples <= 2001.0, key + ".resolution", e.resolution,
          "must give 3 to 2001 samples a side of " + key + ".size (" + valueText(e.size) + ")");
  require(finiteIn(e.angle, 0.0, 0.7853981633974483), key + ".angle", e.angle, "must be in [0, pi/4] rad");
  require(std::isfinite(e.direction), key + ".direction", e.direction, "must be finite");
}

void validateConfig(const Config& c) {
  require(c.robot.max_modules >= 1, "robot.max_modules", c.robot.max_modules, "must be >= 1");
  require(std::isfinite(c.robot.root_body_density) && c.robot.root_body_density > 0.0, "robot.root_body_density",
          c.robot.root_body_density, "must be positive");
  require(c.physics.timestep > 0.0 && c.physics.timestep <= 0.05, "physics.timestep", c.physics.timestep,
          "must be in (0, 0.05] s");
  require(c.physics.armature >= 0.0, "physics.armature", c.physics.armature, "must be non-negative");
  for (int k = 0; k < 3; ++k) {
    require(std::isfinite(c.physics.friction[k]) && c.physics.friction[k] >= 0.0, "physics.friction",
            c.physics.friction, "must be finite and non-negative");
  }
  validateEnvironment(c.environment, "environment");
  {
    const EvolutionConfig& e = c.evolution;
    require(e.environment_period >= 1, "evolution.environment_period", e.environment_period, "must be >= 1");
    for (std::size_t k = 0; k < e.environments.size(); ++k) {
      validateEnvironment(e.environments[k], "evolution.environments[" + std::to_string(k) + "]");
    }
    const std::size_t n = e.environments.size();
    const std::string listed = countText(n, "environment");
    switch (e.environment_schedule) {
      case EnvironmentSchedule::kStatic:
        requireOf(n == 0, "evolution.environments", listed,
                  "must be left out while evolution.environment_schedule is static (the section environment is "
                  "the world of a static run)");
        break;
      case EnvironmentSchedule::kSwitch:
        requireOf(n == 2, "evolution.environments", listed,
                  "must list 2 environments for the schedule switch (before and from generation "
                  "evolution.environment_period)");
        break;
      case EnvironmentSchedule::kAlternate:
        requireOf(n >= 2, "evolution.environments", listed,
                  "must list at least 2 environments for the schedule alternate");
        break;
      case EnvironmentSchedule::kRandom:
        requireOf(n >= 1, "evolution.environments", listed, "must list at least 1 environment for the schedule random");
        break;
    }
    requireOf(e.environment_schedule == EnvironmentSchedule::kStatic || c.environment == EnvironmentConfig{},
              "environment", "",
              "must be left out with a schedule other than static: give every world in evolution.environments");
  }
  require(!c.physics.actuator_force_limited || c.robot.hinge_effort > 0.0, "robot.hinge_effort", c.robot.hinge_effort,
          "must be positive when physics.actuator_force_limited is true");
  require(c.cpg.neighbour_distance >= 0, "cpg.neighbour_distance", c.cpg.neighbour_distance, "must be >= 0");
  require(c.cpg.output_limit > 0.0, "cpg.output_limit", c.cpg.output_limit, "must be positive");
  require(finiteIn(c.cppn.weight_replacement_rate, 0.0, 1.0), "cppn.weight_replacement_rate",
          c.cppn.weight_replacement_rate, "must be in [0, 1]");
  require(finiteIn(c.cppn.severe_mutation_prob, 0.0, 1.0), "cppn.severe_mutation_prob", c.cppn.severe_mutation_prob,
          "must be in [0, 1]");
  require(std::isfinite(c.cppn.max_activation_slope), "cppn.max_activation_slope", c.cppn.max_activation_slope,
          "must be finite");
  require(std::isfinite(c.cppn.min_activation_slope) && c.cppn.min_activation_slope <= c.cppn.max_activation_slope,
          "cppn.min_activation_slope", c.cppn.min_activation_slope,
          "must be finite and at most cppn.max_activation_slope (" + valueText(c.cppn.max_activation_slope) + ")");
  require(c.cppn.mutate_slope_prob >= 0.0, "cppn.mutate_slope_prob", c.cppn.mutate_slope_prob, "must not be negative");
  require(c.cppn.slope_mutation_max_power >= 0.0, "cppn.slope_mutation_max_power", c.cppn.slope_mutation_max_power,
          "must not be negative");
  {
    std::set<std::string> slots(c.cppn.core_slot_order.begin(), c.cppn.core_slot_order.end());
    require(c.cppn.core_slot_order.size() == 4 && slots == std::set<std::string>{"front", "right", "back", "left"},
            "cppn.core_slot_order", c.cppn.core_slot_order, "must list front, right, back and left once each");
  }
  require(finiteIn(c.evolution.inheritance_amount, 0.0, 1.0), "evolution.inheritance_amount",
          c.evolution.inheritance_amount, "must be in [0, 1]");
  require(finiteIn(c.evolution.crossover_probability, 0.0, 1.0), "evolution.crossover_probability",
          c.evolution.crossover_probability, "must be in [0, 1]");
  require(finiteIn(c.evolution.mutation_probability, 0.0, 1.0), "evolution.mutation_probability",
          c.evolution.mutation_probability, "must be in [0, 1]");
  validateTask(c.task);
  require(c.brain.grid_size >= 3 && c.brain.grid_size % 2 == 1, "brain.grid_size", c.brain.grid_size,
          "must be odd and >= 3");
  require(c.revde.population >= 3, "revde.population", c.revde.population, "must be >= 3");
  require(c.revde.iterations >= 1, "revde.iterations", c.revde.iterations, "must be >= 1");
  require(c.evolution.population >= 2, "evolution.population", c.evolution.population, "must be >= 2");
  require(c.evolution.offspring >= 1, "evolution.offspring", c.evolution.offspring, "must be >= 1");
  require(c.evolution.generations >= 1, "evolution.generations", c.evolution.generations, "must be >= 1");
  require(c.evolution.tournament_size >= 1, "evolution.tournament_size", c.evolution.tournament_size, "must be >= 1");
  require(c.evolution.offspring <= c.evolution.population, "evolution.offspring", c.evolution.offspring,
          "must not exceed evolution.population (" + valueText(c.evolution.population) + ")");
  const double motion_rate = c.recording.motion_rate;
  require(finiteIn(motion_rate, 0.0, 1000.0), "recording.motion_rate", motion_rate, "must be in [0, 1000] Hz");
  if (motion_rate > 0.0) {
    const double steps = 1.0 / (motion_rate * c.physics.timestep);
    require(
        std::fabs(steps - std::round(steps)) < 1e-6 * steps, "recording.motion_rate", motion_rate,
        "must give a sample period of a whole number of physics.timestep (" + valueText(c.physics.timestep) + " s)");
  }
}

}  // namespace lamarck
