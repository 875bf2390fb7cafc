// Tests of the environments (environment.hpp, config.hpp "environment"): the default world is
// the flat ground of before, byte for byte; rough ground is a height field drawn from its seed
// and present in the compiled model; a slope tilts the floor; robots start above the ground;
// the keys are checked like every other section's.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "lamarck_core/config.hpp"
#include "lamarck_core/environment.hpp"
#include "lamarck_core/evolution.hpp"
#include "lamarck_core/mjcf_builder.hpp"
#include "lamarck_core/robot_file.hpp"
#include "lamarck_core/simulator.hpp"
#include "parse_error.hpp"

namespace {

using lamarck_test::parseError;

/// The bodies of the robot files and of a run's initial population.
std::vector<lamarck::Body> sampleBodies(const lamarck::Config& config) {
  std::vector<lamarck::Body> bodies;
  for (const char* name : {"plus", "snake", "spider", "tee"}) {
    const lamarck::RobotFile robot =
        lamarck::loadRobotFile(std::string(LAMARCK_CONFIG_DIR) + "/robots/" + name + ".yaml");
    bodies.push_back(lamarck::Body::fromSpecs(robot.modules, config.robot.max_modules));
  }
  lamarck::Evolution evolution(config, lamarck::EvolutionMode::kLamarckian, 3);
  for (std::uint32_t id : evolution.breed()) {
    bodies.push_back(evolution.individual(id).body);
  }
  return bodies;
}

lamarck::Body robotFile(const std::string& name) {
  const lamarck::RobotFile robot =
      lamarck::loadRobotFile(std::string(LAMARCK_CONFIG_DIR) + "/robots/" + name + ".yaml");
  return lamarck::Body::fromSpecs(robot.modules, 10);
}

lamarck::EnvironmentConfig rough(std::uint32_t seed) {
  lamarck::EnvironmentConfig e;
  e.kind = lamarck::EnvironmentKind::kRough;
  e.seed = seed;
  e.amplitude = 0.04;
  e.feature_size = 0.4;
  e.size = 4.0;
  e.resolution = 0.05;
  return e;
}

std::string allModels(const lamarck::Config& config) {
  std::string text;
  for (const lamarck::Body& body : sampleBodies(config)) {
    text += lamarck::buildMjcf(body, config.robot, config.physics);
  }
  return text;
}

}  // namespace

TEST(Environment, TheDefaultWorldIsTheFlatGroundOfBefore) {
  // Digests of the models of 54 bodies as the builder made them before environments existed:
  // a change to the default model text changes every run's results.
  lamarck::Config config;
  EXPECT_EQ(lamarck::settingsDigest(allModels(config)), "7140b460fc8f3b36");
  config.robot.inertia = lamarck::BodyInertia::kOriginal;
  config.physics.actuator_force_limited = true;
  config.physics.ground_size = 12.0;
  EXPECT_EQ(lamarck::settingsDigest(allModels(config)), "11dd18485af27fbe");
}

TEST(Environment, TheDefaultEnvironmentBuildsTheModelOfThePhysicsAlone) {
  const lamarck::Config config;
  for (const char* name : {"plus", "spider"}) {
    const lamarck::Body body = robotFile(name);
    EXPECT_EQ(lamarck::buildMjcf(body, config.robot, config.physics, config.environment),
              lamarck::buildMjcf(body, config.robot, config.physics));
  }
  // The simulator's model is that text too.
  const lamarck::Simulator simulator(robotFile("plus"), config);
  EXPECT_EQ(simulator.mjcf(), lamarck::buildMjcf(robotFile("plus"), config.robot, config.physics));
}

TEST(Environment, TheSameSeedGivesTheSameFieldAndAnotherSeedAnother) {
  const lamarck::HeightField a = lamarck::roughTerrain(rough(7));
  const lamarck::HeightField again = lamarck::roughTerrain(rough(7));
  const lamarck::HeightField other = lamarck::roughTerrain(rough(8));
  ASSERT_EQ(a.samples, 81);
  ASSERT_EQ(a.heights.size(), 81U * 81U);
  EXPECT_EQ(a.heights, again.heights);  // bit for bit
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.heights.size(); ++k) {
    differing += a.heights[k] != other.heights[k] ? 1 : 0;
  }
  EXPECT_GT(differing, a.heights.size() * 9 / 10);
  // A change of another key changes the field as well (the lattice is finer).
  lamarck::EnvironmentConfig finer = rough(7);
  finer.feature_size = 0.2;
  EXPECT_NE(lamarck::roughTerrain(finer).heights, a.heights);
}

TEST(Environment, HeightsStayWithinTheAmplitudeAndUseMostOfIt) {
  for (std::uint32_t seed : {1U, 2U, 3U}) {
    lamarck::EnvironmentConfig e = rough(seed);
    e.amplitude = 0.123;
    const lamarck::HeightField field = lamarck::roughTerrain(e);
    const auto [low, high] = std::minmax_element(field.heights.begin(), field.heights.end());
    EXPECT_GE(*low, -0.123);
    EXPECT_LT(*high, 0.123);
    EXPECT_GT(*high - *low, 0.123);  // bumps, not a plane
  }
}

TEST(Environment, TheFieldIsInTheCompiledModelWithItsSizeAndHeights) {
  lamarck::Config config;
  config.environment = rough(5);
  const lamarck::Body body = robotFile("plus");
  const std::string xml = lamarck::buildMjcf(body, config.robot, config.physics, config.environment);
  const lamarck::ModelPtr model = lamarck::compileMjcf(xml, config.environment);
  const mjModel* m = model.get();
  ASSERT_EQ(m->nhfield, 1);
  EXPECT_EQ(m->hfield_nrow[0], 81);
  EXPECT_EQ(m->hfield_ncol[0], 81);
  EXPECT_DOUBLE_EQ(m->hfield_size[0], 2.0);
  EXPECT_DOUBLE_EQ(m->hfield_size[1], 2.0);
  EXPECT_DOUBLE_EQ(m->hfield_size[2], 0.08);
  const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
  ASSERT_GE(ground, 0);
  EXPECT_EQ(m->geom_type[ground], mjGEOM_HFIELD);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * static_cast<std::ptrdiff_t>(ground)], 1.0);
  // MuJoCo's ground is the field's: a ray straight down onto a sample meets the sample's height
  // (rows along y, columns along x).
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  const lamarck::HeightField field = lamarck::roughTerrain(config.environment);
  const mjtByte ground_only[mjNGROUP] = {1, 1, 1, 1, 1, 1};
  for (const auto& [row, column] : {std::pair<int, int>{3, 70}, {40, 40}, {77, 12}, {20, 55}}) {
    const double x = -2.0 + column * field.step();
    const double y = -2.0 + row * field.step();
    const mjtNum start[3] = {x, y, 1.0};
    const mjtNum down[3] = {0.0, 0.0, -1.0};
    int geom = -1;
    const double distance = mj_ray(m, d, start, down, ground_only, 1, 1, &geom);
    ASSERT_EQ(geom, ground) << row << ", " << column;
    EXPECT_NEAR(1.0 - distance, field.at(row, column), 1e-5) << row << ", " << column;
    EXPECT_NEAR(lamarck::groundHeight(config.environment, &field, x, y), field.at(row, column), 1e-12);
  }
  mj_deleteData(d);
  // Built for one environment, compiled for another: refused.
  lamarck::EnvironmentConfig coarser = config.environment;
  coarser.resolution = 0.1;
  EXPECT_THROW(lamarck::compileMjcf(xml, coarser), std::runtime_error);
}

TEST(Environment, RobotsStartAboveRoughGround) {
  for (std::uint32_t seed : {1U, 2U, 3U, 4U}) {
    lamarck::Config config;
    config.environment = rough(seed);
    config.environment.amplitude = 0.1;
    for (const char* name : {"plus", "spider", "snake"}) {
      const lamarck::Simulator simulator(robotFile(name), config);
      const mjModel* m = simulator.model();
      mjData* d = mj_makeData(m);
      d->qpos[2] = lamarck::startHeight(m, config.environment);
      mj_forward(m, d);
      // Nothing sinks into the ground at the start (MuJoCo keeps the heights as floats: the
      // highest may touch to within their rounding), and the start is above the flat drop.
      for (int c = 0; c < d->ncon; ++c) {
        EXPECT_GE(d->contact[c].dist, -1e-7) << name << " seed " << seed;
      }
      EXPECT_GE(d->qpos[2], lamarck::dropHeight(m));
      mj_deleteData(d);
      // And a walk there is stable.
      lamarck::TaskConfig task;
      task.duration = 2.0;
      const std::vector<double> weights(static_cast<std::size_t>(simulator.layout().parameterCount()), 0.5);
      EXPECT_TRUE(simulator.evaluateOne(weights, task).stable) << name << " seed " << seed;
    }
  }
}

TEST(Environment, TheSlopeTiltsTheFloorAndARobotSlidesDownIt) {
  lamarck::Config flat;
  flat.physics.friction = {0.1, 0.005, 0.0001};
  flat.environment.friction = {0.1, 0.005, 0.0001};
  lamarck::Config slope = flat;
  slope.environment.kind = lamarck::EnvironmentKind::kSlope;
  slope.environment.angle = 0.3;
  slope.environment.direction = 1.5707963267948966;  // uphill toward +y
  const lamarck::Body body = robotFile("plus");
  const lamarck::Simulator on_slope(body, slope);
  const mjModel* m = on_slope.model();
  const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
  ASSERT_GE(ground, 0);
  EXPECT_EQ(m->geom_type[ground], mjGEOM_PLANE);
  // The floor's z axis is the slope's normal: tilted by 0.3 rad, leaning toward -y.
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  const mjtNum* axes = d->geom_xmat + 9 * static_cast<std::ptrdiff_t>(ground);
  EXPECT_NEAR(axes[2], 0.0, 1e-9);
  EXPECT_NEAR(axes[5], -std::sin(0.3), 1e-9);
  EXPECT_NEAR(axes[8], std::cos(0.3), 1e-9);
  mj_deleteData(d);
  EXPECT_GT(lamarck::startHeight(m, slope.environment), lamarck::dropHeight(m));
  // A robot whose joints hold still slides downhill (toward -y) on the slope, not on flat ground.
  lamarck::TaskConfig task;
  task.duration = 2.0;
  task.steering = false;
  const std::vector<double> still(static_cast<std::size_t>(on_slope.layout().parameterCount()), 0.0);
  const lamarck::EvaluationResult sliding = on_slope.evaluateOne(still, task);
  const lamarck::EvaluationResult resting = lamarck::Simulator(body, flat).evaluateOne(still, task);
  ASSERT_TRUE(sliding.stable);
  ASSERT_TRUE(resting.stable);
  EXPECT_LT(sliding.final_position[1], -0.3);
  EXPECT_NEAR(sliding.final_position[0], 0.0, 0.05);
  EXPECT_LT(std::hypot(resting.final_position[0], resting.final_position[1]), 0.02);
}

TEST(Environment, TheSectionIsReadCheckedAndWrittenBack) {
  const lamarck::Config c = lamarck::parseConfig(
      "environment: {kind: rough, seed: 9, amplitude: 0.02, feature_size: 0.3, size: 6, resolution: 0.1, "
      "friction: [0.9, 0.01, 0.001]}");
  EXPECT_EQ(c.environment.kind, lamarck::EnvironmentKind::kRough);
  EXPECT_EQ(c.environment.seed, 9U);
  EXPECT_DOUBLE_EQ(c.environment.amplitude, 0.02);
  EXPECT_DOUBLE_EQ(c.environment.friction[0], 0.9);
  EXPECT_TRUE(lamarck::parseConfig(lamarck::configToYaml(c)).environment == c.environment);
  // It travels with the simulation settings, so the digest tells worlds apart.
  const std::string settings = lamarck::simulationSettingsYaml(c);
  EXPECT_NE(settings.find("environment:"), std::string::npos);
  EXPECT_TRUE(lamarck::configFromSimulationSettings(settings).environment == c.environment);
  EXPECT_NE(lamarck::settingsDigest(settings), lamarck::settingsDigest(lamarck::simulationSettingsYaml({})));
  // Errors name the key.
  EXPECT_NE(parseError("environment: {amplitude: -0.1}").find("environment.amplitude"), std::string::npos);
  EXPECT_NE(parseError("environment: {bumps: 3}").find("unknown key 'environment.bumps'"), std::string::npos);
  EXPECT_NE(parseError("environment: {kind: hilly}").find("flat, rough or slope"), std::string::npos);
  EXPECT_NE(parseError("environment: {angle: 1.2}").find("environment.angle"), std::string::npos);
  EXPECT_NE(parseError("environment: {size: 10, resolution: 0.001}").find("environment.resolution"), std::string::npos);
  EXPECT_NE(parseError("physics: {ground_friction: [1, 0, 0]}").find("environment.friction"), std::string::npos);
  // A bag recorded before environments reads its ground friction as the environment's.
  const lamarck::Config old = lamarck::parseRecordedConfig("physics: {ground_friction: [0.8, 0.005, 0.0001]}");
  EXPECT_DOUBLE_EQ(old.environment.friction[0], 0.8);
  EXPECT_EQ(old.environment.kind, lamarck::EnvironmentKind::kFlat);
}
