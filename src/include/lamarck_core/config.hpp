// Every parameter of the suite, read once from one YAML file (config/paper.yaml and friends).
//
// A file may leave out any key: the value then comes from the defaults below, which are the
// paper's protocol (REFERENCE.md). A key that is present but malformed is an error, as is an
// unknown key, so that a typo never silently falls back to a default.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace lamarck {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

/// RoboGen "v1" modules (REFERENCE.md, robot modules).
struct RobotConfig {
  int max_modules = 10;
  std::array<double, 3> core_size{0.089, 0.089, 0.0603};
  double core_mass = 0.250;
  double core_slot_offset = 0.0445;
  std::array<double, 3> brick_size{0.06288625, 0.06288625, 0.0603};
  double brick_mass = 0.030;
  double brick_slot_offset = 0.031443125;
  std::array<double, 3> hinge_frame_size{0.018, 0.053, 0.0165891};
  double hinge_frame_mass = 0.011;
  double hinge_frame_offset = 0.04525;
  std::array<double, 3> hinge_servo1_size{0.0583, 0.0512, 0.020};
  double hinge_servo1_mass = 0.058;
  std::array<double, 3> hinge_servo2_size{0.002, 0.053, 0.053};
  double hinge_servo2_mass = 0.020;
  double hinge_servo_offset = 0.0299;
  double hinge_joint_offset = 0.0119;
  double hinge_range = 1.047197551;
  double hinge_effort = 0.948013269;
  double hinge_velocity = 6.338968228;
};

struct PhysicsConfig {
  double timestep = 0.0005;
  std::string integrator = "RK4";  ///< Euler, RK4 or implicit (MuJoCo 2.2.2)
  double armature = 0.0;           ///< hinge joint armature (kg m^2)
  double kp = 1.0;                 ///< position actuator gain
  double kv = 0.05;                ///< velocity actuator gain (target velocity 0)
  std::array<double, 3> friction{0.7, 0.1, 0.1};
  double gravity = -9.81;
  double ground_size = 20.0;  ///< side of the square ground plane (m)
};

struct CpgConfig {
  double initial_state = 0.70710678118654752;  ///< x and y of every oscillator at t = 0
  int neighbour_distance = 2;                  ///< couple hinges within this tree distance
  double output_limit = 1.0;                   ///< joint target = clip(x_i, -limit, limit) (rad)
};

/// The point-navigation task (REFERENCE.md, simulation and fitness).
struct TaskConfig {
  double duration = 40.0;
  double control_rate = 5.0;
  double sample_rate = 5.0;
  std::vector<Vec2> targets{{1.0, -1.0}, {0.0, -2.0}};
  double target_tolerance = 0.1;  ///< half side of the box around a target
  double path_penalty = 0.1;      ///< omega of the fitness
  double steering_exponent = 7.0;
  bool steering = true;
};

/// Brain genotype: a G x G grid of cells (all but the centre), 14 weights each.
struct BrainConfig {
  int grid_size = 21;
  double init_sigma = 1.0;
  double mutation_probability = 0.8;
  double mutation_sigma = 0.5;
};

/// NEAT settings of the CPPN body genome (MultiNEAT names in REFERENCE.md).
struct CppnConfig {
  double overall_mutation_rate = 0.15;
  double add_link_prob = 0.08;
  double remove_link_prob = 0.02;
  double add_neuron_prob = 0.01;
  double mutate_weights_prob = 0.90;
  double max_weight = 8.0;
  double weight_mutation_max_power = 0.2;
  double weight_replacement_max_power = 1.0;
  double mutate_activation_prob = 0.03;
  int initial_mutations = 10;
};

struct RevdeConfig {
  int population = 10;
  double initial_sigma = 0.5;
  double scaling_factor = 0.5;  ///< F
  double crossover_rate = 0.9;  ///< CR
  int iterations = 10;
};

struct EvolutionConfig {
  int population = 50;
  int offspring = 25;
  int generations = 30;  ///< including the initial population: 50 + 29 x 25 = 775 bodies
  int tournament_size = 2;
  double crossover_probability = 0.8;
  double mutation_probability = 0.8;
  int max_in_flight = 25;             ///< Learn requests in flight at once
  bool fixed_body_lamarckian = true;  ///< inheritance of the fixed-body control runs
};

struct Config {
  RobotConfig robot;
  PhysicsConfig physics;
  CpgConfig cpg;
  TaskConfig task;
  BrainConfig brain;
  CppnConfig cppn;
  RevdeConfig revde;
  EvolutionConfig evolution;
  int threads = 0;  ///< simulation threads; 0 = the machine's cores
};

/// Reads a configuration file; throws std::runtime_error naming the file and the key at fault.
Config loadConfig(const std::string& path);
/// Parses a configuration from YAML text (the same rules as loadConfig).
Config parseConfig(const std::string& yaml_text);
/// The configuration as YAML text (every key), e.g. for recording a run.
std::string configToYaml(const Config& config);

/// Checks values that the types cannot: positive timestep, known integrator, and so on.
void validateConfig(const Config& config);
void validateTask(const TaskConfig& task);

}  // namespace lamarck
