// Every parameter of the suite, read once from one YAML file (config/paper.yaml and friends).
//
// A file may leave out any key: the value then comes from the defaults below, which are the
// paper's experiment (docs/reference.md). A key that is present but malformed is an error, as is an
// unknown key, so that a typo never silently falls back to a default.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace YAML {
class Node;
}

namespace lamarck {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

/// The inertia of the rigid bodies behind a hinge (robot.inertia).
enum class BodyInertia : std::uint8_t {
  kExact,     ///< MuJoCo's, from the boxes' masses, sizes and poses
  kOriginal,  ///< the original code's URDF: diagonal parallel-axis terms only, and each box's
              ///< rotation from its quaternion read as (x, y, z, w) by a formula for (w, x, y, z)
};
const std::vector<std::pair<BodyInertia, std::string>>& enumNames(BodyInertia*);

/// Masses of the core's rigid body: the core, the bricks and hinge frames joined to it without
/// a hinge in between (robot.root_body_mass).
enum class RootBodyMass : std::uint8_t {
  kModules,  ///< the modules' masses below
  kDensity,  ///< every geom of that body at root_body_density, as the original code's robots had:
             ///< its URDF import dropped the root link's mass, so MuJoCo computed it from volume
};
const std::vector<std::pair<RootBodyMass, std::string>>& enumNames(RootBodyMass*);

/// RoboGen "v1" modules (docs/reference.md, "robot").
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
  RootBodyMass root_body_mass = RootBodyMass::kDensity;
  double root_body_density = 1000.0;  ///< kg/m^3, MuJoCo's default geom density
  BodyInertia inertia = BodyInertia::kExact;
};

/// MuJoCo 2.2.2's integrators (physics.integrator); the names are MuJoCo's.
enum class Integrator : std::uint8_t { kEuler, kRk4, kImplicit };
const std::vector<std::pair<Integrator, std::string>>& enumNames(Integrator*);

struct PhysicsConfig {
  double timestep = 0.0005;
  Integrator integrator = Integrator::kRk4;
  double armature = 0.0;  ///< hinge joint armature (kg m^2)
  double kp = 1.0;        ///< position actuator gain
  double kv = 0.05;       ///< velocity actuator gain (target velocity 0)
  /// Sliding, torsional and rolling friction of the robot's geoms.
  std::array<double, 3> friction{0.7, 0.1, 0.1};
  /// Limit both actuators of a hinge to +-robot.hinge_effort. The original code's actuators
  /// had no force limit (the URDF's effort was lost before they were added).
  bool actuator_force_limited = false;
  double gravity = -9.81;
  double ground_size = 20.0;  ///< side of the square ground plane (m)
};

/// The ground a robot walks on (environment.kind; docs/environments.md).
enum class EnvironmentKind : std::uint8_t {
  kFlat,   ///< the plane z = 0 (the paper)
  kRough,  ///< a height field of smoothed value noise, drawn from environment.seed
  kSlope,  ///< a plane through the origin, tilted by environment.angle, rising toward environment.direction
};
const std::vector<std::pair<EnvironmentKind, std::string>>& enumNames(EnvironmentKind*);

/// The world of an evaluation (the section "environment", or one entry of
/// evolution.environments). The defaults are the paper's flat ground; the keys of the other kinds
/// are read, checked and kept whatever the kind, and used only by their kind.
struct EnvironmentConfig {
  EnvironmentKind kind = EnvironmentKind::kFlat;
  /// Sliding, torsional and rolling friction of the ground (MuJoCo's default). A contact takes
  /// the larger value of its two geoms in each component, so robot-ground contacts slide at
  /// max(0.7, 1.0) = 1.0.
  std::array<double, 3> friction{1.0, 0.005, 0.0001};
  // rough
  std::uint32_t seed = 1;     ///< the height field's random stream
  double amplitude = 0.05;    ///< m: heights lie in [-amplitude, amplitude]
  double feature_size = 0.5;  ///< m: spacing of the noise lattice (the size of a bump)
  double size = 10.0;         ///< m: side of the square field, centred on the origin
  double resolution = 0.05;   ///< m: spacing of the field's samples
  // slope
  double angle = 0.0;      ///< rad: the inclination, in [0, pi/4]
  double direction = 0.0;  ///< rad: uphill direction, from +x toward +y

  bool operator==(const EnvironmentConfig& other) const;
  bool operator!=(const EnvironmentConfig& other) const { return !(*this == other); }
};

/// How hinges that share a 2D cell (stacked in z) take their CPG weights (cpg.stacked_hinges).
enum class StackedHinges : std::uint8_t {
  kSeparate,  ///< each its own weight vector entry; write-back keeps the last (the original code)
  kShared,    ///< one entry per genotype location: stacked hinges share their weights
};
const std::vector<std::pair<StackedHinges, std::string>>& enumNames(StackedHinges*);

/// The joint target from an oscillator's x (cpg.output).
enum class CpgOutput : std::uint8_t {
  kTanh,  ///< limit * tanh(x / limit); eq. 2 of the paper for limit 1
  kClip,  ///< clip(x, -limit, limit), the original code
};
const std::vector<std::pair<CpgOutput, std::string>>& enumNames(CpgOutput*);

struct CpgConfig {
  double initial_state = 0.70710678118654752;  ///< x and y of every oscillator at t = 0
  int neighbour_distance = 2;                  ///< couple hinges within this tree distance
  CpgOutput output = CpgOutput::kTanh;
  double output_limit = 1.0;  ///< the targets' bound (rad)
  StackedHinges stacked_hinges = StackedHinges::kSeparate;
};

/// When control starts and which core position steers (task.control_timing).
enum class ControlTiming : std::uint8_t {
  /// The original code: the first control step comes at t = 1 / control_rate (the joints hold 0
  /// until then), and each control step steers by the core position sampled one control period
  /// earlier (the last sample taken before that instant).
  kDelayed,
  kImmediate,  ///< control from t = 0 with the current position
};
const std::vector<std::pair<ControlTiming, std::string>>& enumNames(ControlTiming*);

/// What an evaluation is scored on (task.kind; docs/reference.md, "task").
enum class TaskKind : std::uint8_t {
  kPointNavigation,       ///< the paper's: steer toward task.targets in turn, eq. 5 of the paper
  kUndirectedLocomotion,  ///< the core's displacement |p_T - p_0| in any direction; no steering
  kDirectedLocomotion,    ///< progress along task.heading, less lateral_penalty times the drift across it
};
const std::vector<std::pair<TaskKind, std::string>>& enumNames(TaskKind*);

/// The task of an evaluation (docs/reference.md, "task").
struct TaskConfig {
  TaskKind kind = TaskKind::kPointNavigation;
  double duration = 40.0;
  double control_rate = 5.0;
  double sample_rate = 5.0;
  std::vector<Vec2> targets{{1.0, -1.0}, {0.0, -2.0}};
  double target_tolerance = 0.1;  ///< half side of the box around a target
  double path_penalty = 0.1;      ///< omega of the fitness
  double steering_exponent = 7.0;
  bool steering = true;
  ControlTiming control_timing = ControlTiming::kDelayed;
  /// Directed locomotion: the direction to walk, in radians from +x toward +y (default -pi/2,
  /// toward -y, where the paper's targets lie).
  double heading = -1.5707963267948966;
  double lateral_penalty = 1.0;  ///< directed locomotion: per metre of drift across the heading
};

/// Brain genotype: a G x G grid of cells (all but the centre), 14 weights each.
struct BrainConfig {
  int grid_size = 21;
  double init_sigma = 1.0;
  double mutation_probability = 0.8;
  double mutation_sigma = 0.5;
};

/// NEAT settings of the CPPN body genome (the MultiNEAT settings of the original code; docs/reference.md).
/// How a body genome is mutated (cppn.mutation_operator).
enum class CppnMutationOperator : std::uint8_t {
  /// As MultiNEAT 0.10 ran it in the original code: a "severe" weight mutation that changes
  /// nothing but reports success, the newest links always redrawn, remove-link never taking the
  /// newest link and giving up silently, add-neuron deleting the link it splits, add-link by
  /// MultiNEAT's split depth (docs/paper_vs_code.md, rows 17 to 21).
  kMultiNeat,
  /// One operator that always changes the genome: uniform choices among the valid candidates.
  kUniform,
};

/// Which of the CPPN's inputs MultiNEAT's structural rules treat as the bias (cppn.bias_input):
/// its links are never split and do not count as a hidden node's input.
enum class CppnBiasInput : std::uint8_t {
  kChainLength,  ///< MultiNEAT's bias is its last input, the chain length in the original code
  kConstant,     ///< the constant 1 (input 0)
};

/// Body recombination of two parents (cppn.crossover).
enum class CppnCrossover : std::uint8_t {
  kNeat,  ///< NEAT crossover, genes aligned by innovation number
  /// A copy of the first tournament winner's genome: what the original code did, since MultiNEAT
  /// mates two genomes of equal ID into the mother.
  kFirstParent,
};

/// Which CPPN output wins a choice of module type or rotation (cppn.output_choice).
enum class OutputChoice : std::uint8_t {
  kHighest,  ///< the paper
  kLowest,   ///< the original code's argmin
};

/// The names a configuration file uses for an enum's values.
const std::vector<std::pair<CppnMutationOperator, std::string>>& enumNames(CppnMutationOperator*);
const std::vector<std::pair<CppnBiasInput, std::string>>& enumNames(CppnBiasInput*);
const std::vector<std::pair<CppnCrossover, std::string>>& enumNames(CppnCrossover*);
const std::vector<std::pair<OutputChoice, std::string>>& enumNames(OutputChoice*);

struct CppnConfig {
  double add_link_prob = 0.08;
  double remove_link_prob = 0.02;
  double add_neuron_prob = 0.01;
  double mutate_weights_prob = 0.90;
  double max_weight = 8.0;
  double weight_mutation_max_power = 0.2;
  double weight_replacement_max_power = 1.0;
  double mutate_activation_prob = 0.03;
  /// MultiNEAT's WeightReplacementRate: the share of links a weight mutation redraws.
  double weight_replacement_rate = 0.2;
  /// MultiNEAT's MutateWeightsSevereProb: the chance that a weight mutation is "severe", which
  /// in MultiNEAT 0.10 draws new weights and never stores them (kMultiNeat only).
  double severe_mutation_prob = 0.25;
  /// The slope A of a hidden node's activation, drawn uniformly in [min, max] when the node is
  /// made (MultiNEAT's MinActivationA, MaxActivationA); outputs take (min + max) / 2.
  double min_activation_slope = 0.05;
  double max_activation_slope = 6.0;
  /// Roulette weight of the slope mutation (MutateActivationAProb), which perturbs every hidden
  /// node's slope by U(-power, power) (ActivationAMutationMaxPower) and clamps it to the range.
  double mutate_slope_prob = 0.0;
  double slope_mutation_max_power = 0.5;
  CppnMutationOperator mutation_operator = CppnMutationOperator::kMultiNeat;
  CppnBiasInput bias_input = CppnBiasInput::kChainLength;
  int initial_mutations = 10;
  CppnCrossover crossover = CppnCrossover::kNeat;
  OutputChoice output_choice = OutputChoice::kHighest;
  /// The order in which development visits the core's four slots (the original code's order).
  std::vector<std::string> core_slot_order{"front", "left", "back", "right"};
};

/// How each RevDE iteration forms its triples (w_i, w_j, w_k) (revde.triples).
enum class RevdeTriples : std::uint8_t {
  /// The original code: w_i is every member in turn, w_j and w_k the members at the same place of
  /// two independent random permutations, so a triple may repeat a member.
  kPermutations,
  kDistinct,  ///< consecutive members of one random permutation, never repeating
};
const std::vector<std::pair<RevdeTriples, std::string>>& enumNames(RevdeTriples*);

struct RevdeConfig {
  int population = 10;
  double initial_sigma = 0.5;
  double scaling_factor = 0.5;  ///< F
  double crossover_rate = 0.9;  ///< CR
  int iterations = 10;
  RevdeTriples triples = RevdeTriples::kPermutations;
  /// Binomial crossover always takes at least one dimension from the mutant (classic DE's
  /// j_rand). The paper's eq. de2 and the original code have no such forced dimension.
  bool force_one_dimension = false;
};

/// Which of an individual's two fitnesses compares parents (evolution.brain_parent).
enum class ParentFitness : std::uint8_t {
  kBeforeLearning,  ///< the fitness of the inherited brain, as the original code
  kAfterLearning,   ///< the fitness after learning, the one selection uses
};
const std::vector<std::pair<ParentFitness, std::string>>& enumNames(ParentFitness*);

/// How a Lamarckian system writes the learned brain back (evolution.inheritance), with
/// evolution.inheritance_amount a in [0, 1]. Darwinian systems write nothing back.
enum class InheritanceRule : std::uint8_t {
  /// The genes a body reads move by the fraction a of the learned change: w + a (w' - w). At
  /// a = 1 they take the learned weights exactly (the paper's Lamarckian system).
  kFraction,
  /// The learned weights are written back whole with probability a, otherwise not at all.
  kProbability,
};
const std::vector<std::pair<InheritanceRule, std::string>>& enumNames(InheritanceRule*);

/// Which environment each generation's newborns learn and are evaluated in
/// (evolution.environment_schedule), over the list evolution.environments, with K =
/// evolution.environment_period.
enum class EnvironmentSchedule : std::uint8_t {
  kStatic,     ///< every generation in the section "environment" (the list stays empty)
  kSwitch,     ///< generations 0 .. K-1 in the first of two environments, K and later in the second
  kAlternate,  ///< generation g in environment floor(g / K) mod n
  kRandom,     ///< every K generations, one of the n drawn from the run's seed
};
const std::vector<std::pair<EnvironmentSchedule, std::string>>& enumNames(EnvironmentSchedule*);

/// What happens to the survivors of the old population when the environment changes
/// (evolution.survivors_in_new_environment).
enum class SurvivorsInNewEnvironment : std::uint8_t {
  kKeep,        ///< they keep the fitness measured in the environment they were evaluated in
  kReevaluate,  ///< their learned brains are evaluated once in the new one (no learning): that
                ///< fitness is theirs from then on
};
const std::vector<std::pair<SurvivorsInNewEnvironment, std::string>>& enumNames(SurvivorsInNewEnvironment*);

struct EvolutionConfig {
  int population = 50;
  int offspring = 25;
  int generations = 30;  ///< including the initial population: 50 + 29 x 25 = 775 bodies
  int tournament_size = 2;
  /// The two parents of a newborn are two different individuals (the original code draws the
  /// second tournament again until it picks another individual).
  bool distinct_parents = true;
  double crossover_probability = 0.8;  ///< of the body genomes, with cppn.crossover "neat"
  double mutation_probability = 0.8;   ///< of the newborn's body genome
  /// The fitness that decides which parent gives the brain.
  ParentFitness brain_parent = ParentFitness::kBeforeLearning;
  /// Darwinian runs: write the learned weights of the initial population back into its brain
  /// genotypes, as the original code did by accident (later generations are not written back).
  bool darwinian_initial_write_back = false;
  InheritanceRule inheritance = InheritanceRule::kFraction;
  double inheritance_amount = 1.0;  ///< a: the fraction written back, or its probability
  /// Evaluate every learned newborn of generation 1 onwards once more with its inheritance twin
  /// (evolution.hpp: twinBrainOfParent): one evaluation each, no random draw, no other result
  /// changed.
  bool inheritance_twin = true;
  EnvironmentSchedule environment_schedule = EnvironmentSchedule::kStatic;
  int environment_period = 1;  ///< K of the schedule, in generations
  std::vector<EnvironmentConfig> environments;
  SurvivorsInNewEnvironment survivors_in_new_environment = SurvivorsInNewEnvironment::kKeep;
};

/// What a run records besides what the experiment computes. Changes no result.
struct RecordingConfig {
  /// Samples per simulated second of the whole state of each individual's evaluated brain (its
  /// motion), recorded in the run's bag for replay without simulation; 0: none. A sample
  /// period must be a whole number of physics timesteps.
  double motion_rate = 25.0;
};

struct Config {
  RobotConfig robot;
  PhysicsConfig physics;
  EnvironmentConfig environment;
  CpgConfig cpg;
  TaskConfig task;
  BrainConfig brain;
  CppnConfig cppn;
  RevdeConfig revde;
  EvolutionConfig evolution;
  RecordingConfig recording;
};

/// The word a configuration file uses for an option's value.
template <typename T>
const std::string& enumName(T value) {
  for (const auto& [v, name] : enumNames(static_cast<T*>(nullptr))) {
    if (v == value) {
      return name;
    }
  }
  throw std::logic_error("enumName: a value without a name");
}

/// The words of an option, as "a, b or c".
template <typename T>
std::string enumChoices() {
  const auto& names = enumNames(static_cast<T*>(nullptr));
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    text += (i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ")) + names[i].second;
  }
  return text;
}

/// Sets `value` to the option's value named `word`; false (and `value` unchanged) for a word
/// the option does not have.
template <typename T>
bool enumFromName(const std::string& word, T& value) {
  for (const auto& [v, name] : enumNames(static_cast<T*>(nullptr))) {
    if (name == word) {
      value = v;
      return true;
    }
  }
  return false;
}

/// The value named `word` of option `key`; throws std::runtime_error naming both and the words.
template <typename T>
T parseEnum(const std::string& key, const std::string& word) {
  T value{};
  if (!enumFromName(word, value)) {
    throw std::runtime_error("'" + key + "' is '" + word + "'; it must be " + enumChoices<T>());
  }
  return value;
}

/// Reads a configuration file; throws std::runtime_error naming the file and the key at fault.
Config loadConfig(const std::string& path);
/// Parses a configuration from YAML text (the same rules as loadConfig).
Config parseConfig(const std::string& yaml_text);
/// The configuration as YAML text (every key), e.g. for recording a run.
std::string configToYaml(const Config& config);
/// A configuration a run recorded (RunInfo.config_yaml). Keys that earlier versions recorded and
/// that are no longer part of the experiment are dropped first: threads and
/// evolution.max_in_flight (deployment settings, now node parameters) and
/// cppn.overall_mutation_rate (never used). A physics.ground_friction recorded before
/// environments existed is read as environment.friction.
Config parseRecordedConfig(const std::string& yaml_text);
/// The settings that decide what a simulation or a learning computes besides the task (sections
/// robot, physics, environment, cpg, revde), as sent in every Evaluate and Learn request (the task travels
/// as a TaskSettings message of its own).
std::string simulationSettingsYaml(const Config& config);
/// Parses settings made by simulationSettingsYaml (other sections are refused; sections left
/// out keep their defaults); throws std::runtime_error naming the problem.
Config configFromSimulationSettings(const std::string& yaml_text);
/// A fingerprint of settings text (16 hex digits): a response states the digest of what it ran.
std::string settingsDigest(const std::string& text);

/// A value out of its range, as validateConfig and its parts find it. what() is
/// "config: <key>: <value> <rule>" (e.g. "config: evolution.population: -3 must be >= 2"); the
/// file readers (parseConfig, loadConfig) add the line of the key, and its file when that is a
/// `base` file. A rule about a whole section has no value: "config: <key> <rule>".
class ConfigValueError : public std::runtime_error {
 public:
  ConfigValueError(const std::string& key, const std::string& value, const std::string& rule);
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string key_;
  std::string value_;
  std::string rule_;
};

/// Checks values that the types cannot: positive timestep, known integrator, and so on. Throws
/// ConfigValueError naming the first value out of its range.
void validateConfig(const Config& config);
void validateTask(const TaskConfig& task);
/// Checks one environment; `key` names it in the error ("environment", "evolution.environments[1]").
void validateEnvironment(const EnvironmentConfig& environment, const std::string& key);

}  // namespace lamarck
