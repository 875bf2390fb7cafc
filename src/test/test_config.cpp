#include <gtest/gtest.h>

#include <fstream>

#include "lamarck_core/config.hpp"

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
  lamarck::Config c = lamarck::parseConfig("task: {duration: 7.5, targets: [[2, 3]]}\nthreads: 3\n");
  const lamarck::Config back = lamarck::parseConfig(lamarck::configToYaml(c));
  EXPECT_DOUBLE_EQ(back.task.duration, 7.5);
  ASSERT_EQ(back.task.targets.size(), 1U);
  EXPECT_DOUBLE_EQ(back.task.targets[0].x, 2.0);
  EXPECT_EQ(back.threads, 3);
  EXPECT_EQ(back.physics.integrator, c.physics.integrator);
}

TEST(Config, TheTwoProfilesDifferWhereThePaperAndItsCodeDo) {
  const lamarck::Config paper = lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper.yaml");
  const lamarck::Config code = lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper_code.yaml");
  // Both: the original's physics and timing where the paper is silent.
  for (const lamarck::Config* c : {&paper, &code}) {
    EXPECT_DOUBLE_EQ(c->physics.ground_friction[0], 1.0);
    EXPECT_FALSE(c->physics.actuator_force_limited);
    EXPECT_EQ(c->robot.root_body_mass, "density");
    EXPECT_EQ(c->task.control_timing, "delayed");
    EXPECT_EQ(c->evolution.brain_parent, "before_learning");
    EXPECT_TRUE(c->evolution.distinct_parents);
    EXPECT_EQ(c->revde.triples, "permutations");
    EXPECT_FALSE(c->revde.force_one_dimension);
    EXPECT_EQ(c->cppn.core_slot_order, (std::vector<std::string>{"front", "left", "back", "right"}));
  }
  EXPECT_EQ(paper.physics.integrator, "Euler");  // the timestep study's choice
  EXPECT_EQ(code.physics.integrator, "RK4");
  EXPECT_DOUBLE_EQ(code.physics.timestep, 0.0005);
  EXPECT_EQ(paper.cpg.output, "tanh");
  EXPECT_EQ(code.cpg.output, "clip");
  EXPECT_NEAR(paper.cpg.initial_state, 0.7071067811865475, 1e-15);
  EXPECT_NEAR(code.cpg.initial_state, 0.7853981633974483, 1e-15);
  EXPECT_EQ(paper.cppn.crossover, "neat");
  EXPECT_EQ(code.cppn.crossover, "first_parent");
  EXPECT_EQ(paper.cppn.output_choice, "highest");
  EXPECT_EQ(code.cppn.output_choice, "lowest");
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
  EXPECT_THROW(lamarck::parseConfig("physics: {ground_friction: [-1, 0, 0]}"), std::runtime_error);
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

TEST(Config, DeploymentSettingsAreNotPartOfTheExperiment) {
  const lamarck::Config paper = lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper.yaml");
  lamarck::Config deployed = paper;
  deployed.threads = 7;
  deployed.evolution.max_in_flight = 3;
  EXPECT_EQ(lamarck::experimentYaml(deployed), lamarck::experimentYaml(paper));
  EXPECT_NE(lamarck::configToYaml(deployed), lamarck::configToYaml(paper));
  deployed.evolution.offspring = 24;
  EXPECT_NE(lamarck::experimentYaml(deployed), lamarck::experimentYaml(paper));
}
