// The ranges of the configuration's values: validateConfig, validateTask, validateEnvironment.
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "lamarck_core/config.hpp"

namespace lamarck {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) {
    throw std::runtime_error("config: " + what);
  }
}

}  // namespace

void validateTask(const TaskConfig& t) {
  require(std::isfinite(t.duration) && t.duration > 0.0 && t.duration <= 3600.0,
          "task.duration must be in (0, 3600] s");
  require(std::isfinite(t.control_rate) && t.control_rate > 0.0 && t.control_rate <= 1000.0,
          "task.control_rate must be in (0, 1000] Hz");
  require(std::isfinite(t.sample_rate) && t.sample_rate > 0.0 && t.sample_rate <= 1000.0,
          "task.sample_rate must be in (0, 1000] Hz");
  require(!t.targets.empty() && t.targets.size() <= 100, "task.targets must list 1 to 100 targets");
  for (const Vec2& p : t.targets) {
    require(std::isfinite(p.x) && std::isfinite(p.y), "task.targets must be finite");
  }
  require(std::isfinite(t.target_tolerance) && t.target_tolerance > 0.0, "task.target_tolerance must be positive");
  require(std::isfinite(t.path_penalty) && t.path_penalty >= 0.0, "task.path_penalty must be non-negative");
  require(std::isfinite(t.steering_exponent) && t.steering_exponent >= 0.0,
          "task.steering_exponent must be non-negative");
  require(std::isfinite(t.heading), "task.heading must be finite");
  require(std::isfinite(t.lateral_penalty) && t.lateral_penalty >= 0.0, "task.lateral_penalty must be non-negative");
}

void validateEnvironment(const EnvironmentConfig& e, const std::string& key) {
  for (double f : e.friction) {
    require(std::isfinite(f) && f >= 0.0, key + ".friction must be finite and non-negative");
  }
  require(std::isfinite(e.amplitude) && e.amplitude > 0.0 && e.amplitude <= 1.0,
          key + ".amplitude must be in (0, 1] m (for no bumps: kind flat)");
  require(std::isfinite(e.size) && e.size > 0.0 && e.size <= 100.0, key + ".size must be in (0, 100] m");
  require(std::isfinite(e.feature_size) && e.feature_size > 0.0 && e.feature_size <= e.size,
          key + ".feature_size must be positive and at most " + key + ".size");
  require(std::isfinite(e.resolution) && e.resolution > 0.0, key + ".resolution must be positive");
  const double samples = e.size / e.resolution + 1.0;
  require(samples >= 3.0 && samples <= 2001.0,
          key + ".size / " + key + ".resolution must give 3 to 2001 samples a side");
  require(std::isfinite(e.angle) && e.angle >= 0.0 && e.angle <= 0.7853981633974483,
          key + ".angle must be in [0, pi/4] rad");
  require(std::isfinite(e.direction), key + ".direction must be finite");
}

void validateConfig(const Config& c) {
  require(c.robot.max_modules >= 1, "robot.max_modules must be at least 1");
  require(std::isfinite(c.robot.root_body_density) && c.robot.root_body_density > 0.0,
          "robot.root_body_density must be positive");
  require(c.physics.timestep > 0.0 && c.physics.timestep <= 0.05, "physics.timestep must be in (0, 0.05] s");
  require(c.physics.armature >= 0.0, "physics.armature must be non-negative");
  for (int k = 0; k < 3; ++k) {
    require(std::isfinite(c.physics.friction[k]) && c.physics.friction[k] >= 0.0,
            "physics.friction must be finite and non-negative");
  }
  validateEnvironment(c.environment, "environment");
  {
    const EvolutionConfig& e = c.evolution;
    require(e.environment_period >= 1, "evolution.environment_period must be at least 1");
    for (std::size_t k = 0; k < e.environments.size(); ++k) {
      validateEnvironment(e.environments[k], "evolution.environments[" + std::to_string(k) + "]");
    }
    const std::size_t n = e.environments.size();
    switch (e.environment_schedule) {
      case EnvironmentSchedule::kStatic:
        require(n == 0,
                "evolution.environments lists environments, but evolution.environment_schedule is static (the "
                "section environment is the world of a static run)");
        break;
      case EnvironmentSchedule::kSwitch:
        require(n == 2,
                "evolution.environments must list 2 environments for the schedule switch (before and from "
                "generation evolution.environment_period)");
        break;
      case EnvironmentSchedule::kAlternate:
        require(n >= 2, "evolution.environments must list at least 2 environments for the schedule alternate");
        break;
      case EnvironmentSchedule::kRandom:
        require(n >= 1, "evolution.environments must list at least 1 environment for the schedule random");
        break;
    }
    require(e.environment_schedule == EnvironmentSchedule::kStatic || c.environment == EnvironmentConfig{},
            "environment: with a schedule other than static, give every world in evolution.environments and leave "
            "the section environment out");
  }
  require(!c.physics.actuator_force_limited || c.robot.hinge_effort > 0.0,
          "robot.hinge_effort must be positive when physics.actuator_force_limited is true");
  require(c.cpg.neighbour_distance >= 0, "cpg.neighbour_distance must be non-negative");
  require(c.cpg.output_limit > 0.0, "cpg.output_limit must be positive");
  require(c.cppn.weight_replacement_rate >= 0.0 && c.cppn.weight_replacement_rate <= 1.0,
          "cppn.weight_replacement_rate must be in [0, 1]");
  require(c.cppn.severe_mutation_prob >= 0.0 && c.cppn.severe_mutation_prob <= 1.0,
          "cppn.severe_mutation_prob must be in [0, 1]");
  require(std::isfinite(c.cppn.min_activation_slope) && std::isfinite(c.cppn.max_activation_slope) &&
              c.cppn.min_activation_slope <= c.cppn.max_activation_slope,
          "cppn.min_activation_slope must be finite and at most cppn.max_activation_slope");
  require(c.cppn.mutate_slope_prob >= 0.0, "cppn.mutate_slope_prob must not be negative");
  require(c.cppn.slope_mutation_max_power >= 0.0, "cppn.slope_mutation_max_power must not be negative");
  {
    std::set<std::string> slots(c.cppn.core_slot_order.begin(), c.cppn.core_slot_order.end());
    require(c.cppn.core_slot_order.size() == 4 && slots == std::set<std::string>{"front", "right", "back", "left"},
            "cppn.core_slot_order must list front, right, back and left once each");
  }
  require(c.evolution.inheritance_amount >= 0.0 && c.evolution.inheritance_amount <= 1.0,
          "evolution.inheritance_amount must be in [0, 1]");
  require(c.evolution.crossover_probability >= 0.0 && c.evolution.crossover_probability <= 1.0 &&
              c.evolution.mutation_probability >= 0.0 && c.evolution.mutation_probability <= 1.0,
          "evolution.crossover_probability and evolution.mutation_probability must be in [0, 1]");
  validateTask(c.task);
  require(c.brain.grid_size >= 3 && c.brain.grid_size % 2 == 1, "brain.grid_size must be odd and at least 3");
  require(c.revde.population >= 3, "revde.population must be at least 3");
  require(c.revde.iterations >= 1, "revde.iterations must be at least 1");
  require(c.evolution.population >= 2 && c.evolution.offspring >= 1 && c.evolution.generations >= 1,
          "evolution: population >= 2, offspring >= 1, generations >= 1");
  require(c.evolution.tournament_size >= 1, "evolution.tournament_size must be at least 1");
  require(c.evolution.offspring <= c.evolution.population, "evolution.offspring must not exceed the population");
  const double motion_rate = c.recording.motion_rate;
  require(std::isfinite(motion_rate) && motion_rate >= 0.0 && motion_rate <= 1000.0,
          "recording.motion_rate must be in [0, 1000] Hz");
  if (motion_rate > 0.0) {
    const double steps = 1.0 / (motion_rate * c.physics.timestep);
    require(std::fabs(steps - std::round(steps)) < 1e-6 * steps,
            "recording.motion_rate: its sample period must be a whole number of physics timesteps");
  }
}

}  // namespace lamarck
