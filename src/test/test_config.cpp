#include <gtest/gtest.h>

#include <fstream>

#include "lamarck_core/config.hpp"
#include "parse_error.hpp"

TEST(Config, PaperFileMatchesTheProtocol) {
  const lamarck::Config c = lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper.yaml");
  EXPECT_EQ(c.robot.max_modules, 10);
  EXPECT_DOUBLE_EQ(c.task.duration, 40.0);
  ASSERT_EQ(c.task.targets.size(), 2U);
  EXPECT_DOUBLE_EQ(c.task.targets[1].y, -2.0);
  EXPECT_EQ(c.revde.iterations, 10);
  EXPECT_EQ(c.evolution.population, 50);
  EXPECT_EQ(c.brain.grid_size, 21);
}

TEST(Config, UnknownAndMalformedKeysAreErrors) {
  EXPECT_THROW(lamarck::parseConfig("task: {durration: 3}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("task: {duration: fast}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("physics: {integrator: Verlet}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("task: {duration: -1}"), std::runtime_error);
  try {
    lamarck::parseConfig("revde: {populaton: 3}");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("revde.populaton"), std::string::npos);
  }
}

TEST(Config, BaseFileIsOverridden) {
  const std::string path = "/tmp/lamarck_test_config_override.yaml";
  {
    std::ofstream out(path);
    out << "base: " << LAMARCK_CONFIG_DIR << "/paper.yaml\ntask: {duration: 12}\n";
  }
  const lamarck::Config c = lamarck::loadConfig(path);
  EXPECT_DOUBLE_EQ(c.task.duration, 12.0);
  EXPECT_DOUBLE_EQ(c.task.path_penalty, 0.1);
  EXPECT_EQ(c.revde.population, 10);
}

TEST(Config, RoundTripsThroughYaml) {
  lamarck::Config c = lamarck::parseConfig("task: {duration: 7.5, targets: [[2, 3]]}\n");
  const lamarck::Config back = lamarck::parseConfig(lamarck::configToYaml(c));
  EXPECT_DOUBLE_EQ(back.task.duration, 7.5);
  ASSERT_EQ(back.task.targets.size(), 1U);
  EXPECT_DOUBLE_EQ(back.task.targets[0].x, 2.0);
  EXPECT_EQ(back.physics.integrator, c.physics.integrator);
}

TEST(Config, TheTwoProfilesDifferWhereThePaperAndItsCodeDo) {
  const lamarck::Config paper = lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper.yaml");
  const lamarck::Config code = lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper_code.yaml");
  // Both: the original's physics and timing where the paper is silent.
  for (const lamarck::Config* c : {&paper, &code}) {
    EXPECT_DOUBLE_EQ(c->environment.friction[0], 1.0);
    EXPECT_FALSE(c->physics.actuator_force_limited);
    EXPECT_EQ(c->robot.root_body_mass, lamarck::RootBodyMass::kDensity);
    EXPECT_EQ(c->task.control_timing, lamarck::ControlTiming::kDelayed);
    EXPECT_EQ(c->evolution.brain_parent, lamarck::ParentFitness::kBeforeLearning);
    EXPECT_TRUE(c->evolution.distinct_parents);
    EXPECT_EQ(c->revde.triples, lamarck::RevdeTriples::kPermutations);
    EXPECT_FALSE(c->revde.force_one_dimension);
    EXPECT_EQ(c->cppn.core_slot_order, (std::vector<std::string>{"front", "left", "back", "right"}));
  }
  EXPECT_EQ(paper.physics.integrator, lamarck::Integrator::kEuler);  // the timestep study's choice
  EXPECT_EQ(code.physics.integrator, lamarck::Integrator::kRk4);
  EXPECT_DOUBLE_EQ(code.physics.timestep, 0.0005);
  EXPECT_EQ(paper.cpg.output, lamarck::CpgOutput::kTanh);
  EXPECT_EQ(code.cpg.output, lamarck::CpgOutput::kClip);
  EXPECT_NEAR(paper.cpg.initial_state, 0.7071067811865475, 1e-15);
  EXPECT_NEAR(code.cpg.initial_state, 0.7853981633974483, 1e-15);
  EXPECT_EQ(paper.cppn.crossover, lamarck::CppnCrossover::kNeat);
  EXPECT_EQ(code.cppn.crossover, lamarck::CppnCrossover::kFirstParent);
  EXPECT_EQ(paper.cppn.output_choice, lamarck::OutputChoice::kHighest);
  EXPECT_EQ(code.cppn.output_choice, lamarck::OutputChoice::kLowest);
  EXPECT_DOUBLE_EQ(paper.evolution.mutation_probability, 0.8);
  EXPECT_DOUBLE_EQ(code.evolution.mutation_probability, 1.0);
  EXPECT_FALSE(paper.evolution.darwinian_initial_write_back);
  EXPECT_TRUE(code.evolution.darwinian_initial_write_back);
}

TEST(Config, NewKeysRejectUnknownValues) {
  EXPECT_THROW(lamarck::parseConfig("cpg: {output: sigmoid}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("cppn: {crossover: uniform}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("cppn: {core_slot_order: [front, left]}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("evolution: {brain_parent: mean}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("task: {control_timing: late}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("revde: {triples: random}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("robot: {root_body_mass: heavy}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("environment: {friction: [-1, 0, 0]}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("physics: {ground_friction: [1, 0, 0]}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("evolution: {fixed_body_lamarckian: true}"), std::runtime_error);
}

TEST(Config, SimulationSettingsTravelAsTextAndTheirDigestTellsThemApart) {
  const lamarck::Config paper = lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper.yaml");
  const std::string settings = lamarck::simulationSettingsYaml(paper);
  for (const char* section : {"robot:", "physics:", "cpg:", "revde:"}) {
    EXPECT_NE(settings.find(section), std::string::npos) << section;
  }
  for (const char* section : {"task:", "evolution:", "cppn:", "brain:", "recording:", "threads:"}) {
    EXPECT_EQ(settings.find(section), std::string::npos) << section;
  }
  // Read back, the settings are the same settings: the same text, the same digest.
  const lamarck::Config back = lamarck::configFromSimulationSettings(settings);
  EXPECT_EQ(lamarck::simulationSettingsYaml(back), settings);
  EXPECT_EQ(back.physics.timestep, paper.physics.timestep);
  EXPECT_EQ(back.revde.population, paper.revde.population);
  const std::string digest = lamarck::settingsDigest(settings);
  EXPECT_EQ(digest.size(), 16U);
  lamarck::Config other = paper;
  other.physics.timestep = 0.001;
  EXPECT_NE(lamarck::settingsDigest(lamarck::simulationSettingsYaml(other)), digest);
  other = paper;
  other.evolution.population = 7;  // not a simulation setting
  EXPECT_EQ(lamarck::settingsDigest(lamarck::simulationSettingsYaml(other)), digest);
  EXPECT_THROW(lamarck::configFromSimulationSettings("evolution: {population: 3}"), std::runtime_error);
  EXPECT_THROW(lamarck::configFromSimulationSettings("physics: {timestep: -1}"), std::runtime_error);
  EXPECT_THROW(lamarck::configFromSimulationSettings("[1, 2"), std::runtime_error);
}

TEST(Config, DeploymentSettingsAreNotPartOfTheExperimentFile) {
  // Simulation threads and Learn requests in flight are node parameters, not configuration.
  EXPECT_THROW(lamarck::parseConfig("threads: 2\n"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("evolution: {max_in_flight: 2}\n"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("cppn: {overall_mutation_rate: 0.15}\n"), std::runtime_error);
}

TEST(Config, AConfigurationRecordedByAnEarlierVersionStillReads) {
  const lamarck::Config paper = lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper.yaml");
  const std::string recorded = lamarck::configToYaml(paper);
  // What a bag of an earlier version holds: the same experiment and the keys since retired.
  std::string earlier = "threads: 4\n" + recorded;
  for (const auto& [section, retired] :
       {std::pair<std::string, std::string>{"\nevolution:\n", "  max_in_flight: 25\n"},
        std::pair<std::string, std::string>{"\ncppn:\n", "  overall_mutation_rate: 0.15\n"}}) {
    const std::size_t at = earlier.find(section);
    ASSERT_NE(at, std::string::npos) << section;
    earlier.insert(at + section.size(), retired);
  }
  EXPECT_THROW(lamarck::parseConfig(earlier), std::runtime_error);
  EXPECT_EQ(lamarck::configToYaml(lamarck::parseRecordedConfig(earlier)), recorded);
  EXPECT_EQ(lamarck::configToYaml(lamarck::parseRecordedConfig(recorded)), recorded);
  EXPECT_THROW(lamarck::parseRecordedConfig("evolution: {generations: three}\n"), std::runtime_error);
  EXPECT_THROW(lamarck::parseRecordedConfig("evolution: {max_in_flights: 2}\n"), std::runtime_error);
}

using lamarck_test::parseError;

TEST(Config, AValueErrorNamesTheKeyItsLineAndTheTypeExpected) {
  EXPECT_EQ(parseError("task:\n  duration: 3\nevolution:\n  generations: three\n"),
            "config: 'evolution.generations' (line 4) must be an integer, not 'three'");
  EXPECT_EQ(parseError("task: {duration: fast}"), "config: 'task.duration' (line 1) must be a number, not 'fast'");
  EXPECT_EQ(parseError("\ntask:\n  steering: [1]\n"),
            "config: 'task.steering' (line 3) must be true or false, not a list of 1");
  EXPECT_EQ(parseError("robot:\n  core_size: [1, 2]\n"),
            "config: 'robot.core_size' (line 2) must be a list of 3 numbers, not a list of 2");
  EXPECT_EQ(parseError("task:\n  targets: [[1, x]]\n"), "config: 'task.targets y' (line 2) must be a number, not 'x'");
  EXPECT_EQ(parseError("physics:\n\n  integrator: Verlet\n"),
            "config: 'physics.integrator' (line 3) is 'Verlet'; it must be Euler, RK4 or implicit");
  EXPECT_EQ(parseError("physics: 3\n"), "config: 'physics' (line 1) must be a map, not '3'");
}

TEST(Config, AnUnknownKeyIsNamedWithItsLineAndTheValidKeys) {
  EXPECT_EQ(parseError("recording:\n  motion_rat: 5\n"),
            "config: unknown key 'recording.motion_rat' (line 2); valid keys: motion_rate");
  EXPECT_EQ(parseError("evolutoin: {}\n"),
            "config: unknown key 'evolutoin' (line 1); valid keys: robot, physics, environment, cpg, task, brain, "
            "cppn, revde, "
            "evolution and recording");
}

TEST(Config, AValueErrorInABaseFileNamesThatFile) {
  const std::string base = "/tmp/lamarck_test_config_bad_base.yaml";
  const std::string top = "/tmp/lamarck_test_config_on_bad_base.yaml";
  {
    std::ofstream out(base);
    out << "# a base with a bad value\nrevde:\n  iterations: many\n";
  }
  {
    std::ofstream out(top);
    out << "base: lamarck_test_config_bad_base.yaml\n\ntask:\n  duration: slow\n";
  }
  const auto error = [](const std::string& path) {
    try {
      lamarck::loadConfig(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // The value of the top file: its own line, without a file name.
  EXPECT_EQ(error(top), top + ": config: 'task.duration' (line 4) must be a number, not 'slow'");
  {
    std::ofstream out(top);
    out << "base: lamarck_test_config_bad_base.yaml\ntask:\n  duration: 3\n";
  }
  // The value of the base file: its line there, and the file.
  EXPECT_EQ(error(top), top +
                            ": config: 'revde.iterations' (line 3 of /tmp/lamarck_test_config_bad_base.yaml) must "
                            "be an integer, not 'many'");
}

namespace {

/// The message of the runtime_error that loading `path` throws ("" when it loads).
std::string loadError(const std::string& path) {
  try {
    lamarck::loadConfig(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

}  // namespace

TEST(Config, AValueOutOfRangeNamesItsKeyValueAndLine) {
  using lamarck_test::parseError;
  EXPECT_EQ(parseError("# a run\nevolution:\n\n  population: -3\n"),
            "config: evolution.population: -3 (line 4) must be >= 2");
  EXPECT_EQ(parseError("evolution: {population: 4, offspring: 0}\n"),
            "config: evolution.offspring: 0 (line 1) must be >= 1");
  EXPECT_EQ(parseError("task:\n  duration: -1\n"), "config: task.duration: -1 (line 2) must be in (0, 3600] s");
  EXPECT_EQ(parseError("evolution:\n  environment_schedule: switch\n  environments:\n    - {kind: flat}\n"
                       "    - {kind: rough, amplitude: 2}\n"),
            "config: evolution.environments[1].amplitude: 2 (line 5) must be in (0, 1] m (for no bumps: kind flat)");
  // A rule broken by a key the file leaves out: its default.
  EXPECT_EQ(parseError("evolution:\n  population: 5\n"),
            "config: evolution.offspring: 25 (the default) must not exceed evolution.population (5)");
}

TEST(Config, ErrorsThroughABaseFileNameTheLineInTheirFile) {
  const std::string base = "/tmp/lamarck_test_config_range_base.yaml";
  const std::string top = "/tmp/lamarck_test_config_range_top.yaml";
  writeFile(base, "# the base\nrevde:\n  iterations: 3\n");
  writeFile(top, "base: lamarck_test_config_range_base.yaml\n\nevolution:\n  populaton: 3\n");
  // A key of the top file, merged into its base's tree, keeps its line.
  EXPECT_EQ(loadError(top).rfind(top + ": config: unknown key 'evolution.populaton' (line 4); valid keys: ", 0), 0U)
      << loadError(top);
  writeFile(top, "base: lamarck_test_config_range_base.yaml\n\nevolution:\n  population: -3\n");
  EXPECT_EQ(loadError(top), top + ": config: evolution.population: -3 (line 4) must be >= 2");
  writeFile(base, "# the base\nrevde:\n  iterations: 0\n");
  writeFile(top, "base: lamarck_test_config_range_base.yaml\n");
  EXPECT_EQ(loadError(top), top + ": config: revde.iterations: 0 (line 3 of " + base + ") must be >= 1");
  // Every shipped configuration has a base: an unknown key laid over quick.yaml.
  writeFile(top, std::string("base: ") + LAMARCK_CONFIG_DIR + "/quick.yaml\ntask:\n  duraton: 3\n");
  EXPECT_EQ(loadError(top).rfind(top + ": config: unknown key 'task.duraton' (line 3); valid keys: ", 0), 0U)
      << loadError(top);
}

TEST(Config, AFileThatCannotBeReadIsNamedOnce) {
  EXPECT_EQ(loadError("/tmp/lamarck_test_config_absent.yaml"),
            "cannot read the configuration file /tmp/lamarck_test_config_absent.yaml: No such file or directory");
  const std::string top = "/tmp/lamarck_test_config_on_absent_base.yaml";
  writeFile(top, "# on a base that is not there\nbase: lamarck_test_config_no_such_base.yaml\n");
  EXPECT_EQ(loadError(top), top +
                                ": 'base' (line 2) names lamarck_test_config_no_such_base.yaml, which cannot be read "
                                "(/tmp/lamarck_test_config_no_such_base.yaml: No such file or directory)");
}
