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
