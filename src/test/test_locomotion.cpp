// The locomotion tasks (task.kind): their fitness on synthetic paths, their steering, and the
// kind as the simulator scores it.
#include <gtest/gtest.h>

#include <cmath>

#include "lamarck_core/locomotion.hpp"
#include "lamarck_core/robot_file.hpp"
#include "lamarck_core/simulator.hpp"

using lamarck::TaskConfig;
using lamarck::TaskKind;
using lamarck::Vec2;

namespace {

TaskConfig taskOf(TaskKind kind) {
  TaskConfig task;
  task.kind = kind;
  return task;
}

}  // namespace

TEST(UndirectedLocomotion, TheDisplacementWhateverThePath) {
  EXPECT_DOUBLE_EQ(lamarck::undirectedLocomotionFitness({{0, 0}, {1, 0}, {3, 4}}), 5.0);
  // A loop back to the start scores nothing, however long.
  EXPECT_DOUBLE_EQ(lamarck::undirectedLocomotionFitness({{0, 0}, {2, 0}, {2, 2}, {0, 0}}), 0.0);
  // Measured from the first sample, not from the origin.
  EXPECT_DOUBLE_EQ(lamarck::undirectedLocomotionFitness({{1, 1}, {1, 3}}), 2.0);
  EXPECT_THROW(lamarck::undirectedLocomotionFitness({}), std::invalid_argument);
}

TEST(DirectedLocomotion, ProgressAlongTheHeadingLessTheDrift) {
  // Heading +x: 2 m along, 1 m across.
  EXPECT_DOUBLE_EQ(lamarck::directedLocomotionFitness({{0, 0}, {2, 1}}, 0.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(lamarck::directedLocomotionFitness({{0, 0}, {2, -1}}, 0.0, 0.5), 1.5);
  // Heading -y, the default: 2 m straight along it.
  EXPECT_NEAR(lamarck::directedLocomotionFitness({{0, 0}, {0, -1}, {0, -2}}, -M_PI / 2, 1.0), 2.0, 1e-12);
  // Walking backwards scores below 0.
  EXPECT_NEAR(lamarck::directedLocomotionFitness({{0, 0}, {0, 1}}, -M_PI / 2, 1.0), -1.0, 1e-12);
  EXPECT_THROW(lamarck::directedLocomotionFitness({}, 0.0, 1.0), std::invalid_argument);
}

TEST(TaskFitness, EachKindScoresItsOwnWay) {
  const std::vector<Vec2> path{{0, 0}, {1, -1}, {0, -2}};
  const lamarck::FitnessResult navigation = lamarck::taskFitness(path, taskOf(TaskKind::kPointNavigation));
  EXPECT_EQ(navigation.targets_reached, 2);
  EXPECT_NEAR(navigation.fitness, 1.8 * std::sqrt(2.0), 1e-9);  // 2.546, eq. 5 of the paper
  const lamarck::FitnessResult undirected = lamarck::taskFitness(path, taskOf(TaskKind::kUndirectedLocomotion));
  EXPECT_DOUBLE_EQ(undirected.fitness, 2.0);
  EXPECT_EQ(undirected.targets_reached, 0);
  EXPECT_NEAR(undirected.path_length, 2.0 * std::sqrt(2.0), 1e-12);
  const lamarck::FitnessResult directed = lamarck::taskFitness(path, taskOf(TaskKind::kDirectedLocomotion));
  EXPECT_NEAR(directed.fitness, 2.0, 1e-12);
}

TEST(TaskSteering, UndirectedNeverSteersAndDirectedSteersTowardTheHeading) {
  const TaskConfig undirected = taskOf(TaskKind::kUndirectedLocomotion);
  lamarck::Steering free(undirected);
  double left = 0.0;
  double right = 0.0;
  free.update({-3.0, 5.0}, left, right);
  EXPECT_EQ(left, 1.0);
  EXPECT_EQ(right, 1.0);
  // Directed along +x, with a single target far along +x: the same factors as point navigation.
  TaskConfig directed = taskOf(TaskKind::kDirectedLocomotion);
  directed.heading = 0.0;
  TaskConfig toward = taskOf(TaskKind::kPointNavigation);
  toward.targets = {{1000.0, 0.0}};
  for (const Vec2& p : {Vec2{1.0, 0.2}, Vec2{1.0, -0.5}, Vec2{-1.0, 1.0}, Vec2{0.3, -2.0}}) {
    lamarck::Steering a(directed);
    lamarck::Steering b(toward);
    double al = 0.0;
    double ar = 0.0;
    double bl = 0.0;
    double br = 0.0;
    a.update(p, al, ar);
    b.update(p, bl, br);
    EXPECT_NEAR(al, bl, 1e-6) << p.x << ", " << p.y;
    EXPECT_NEAR(ar, br, 1e-6) << p.x << ", " << p.y;
    EXPECT_TRUE(al < 1.0 || ar < 1.0);  // off the heading: one side slows
  }
  directed.steering = false;
  lamarck::Steering off(directed);
  off.update({1.0, 3.0}, left, right);
  EXPECT_EQ(left * right, 1.0);
}

TEST(TaskKindNames, ReadFromTheConfigurationAndTheMessages) {
  EXPECT_EQ(lamarck::parseEnum<TaskKind>("task.kind", "undirected_locomotion"), TaskKind::kUndirectedLocomotion);
  EXPECT_EQ(lamarck::enumName(TaskKind::kDirectedLocomotion), "directed_locomotion");
  EXPECT_THROW(lamarck::parseEnum<TaskKind>("task.kind", ""), std::runtime_error);
  EXPECT_THROW(lamarck::parseEnum<TaskKind>("task.kind", "walk"), std::runtime_error);
  const lamarck::Config parsed = lamarck::parseConfig("task: {kind: directed_locomotion, heading: 0.5}");
  EXPECT_EQ(parsed.task.kind, TaskKind::kDirectedLocomotion);
  EXPECT_EQ(parsed.task.heading, 0.5);
  EXPECT_THROW(lamarck::parseConfig("task: {kind: swim}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("task: {lateral_penalty: -1}"), std::runtime_error);
}

TEST(TaskKindInTheSimulator, AnEvaluationIsScoredByItsKind) {
  const lamarck::Config config = lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/test.yaml");
  const lamarck::RobotFile spider = lamarck::loadRobotFile(std::string(LAMARCK_CONFIG_DIR) + "/robots/spider.yaml");
  const lamarck::Simulator simulator(lamarck::Body::fromSpecs(spider.modules, 10), config);
  TaskConfig task = config.task;
  task.kind = TaskKind::kUndirectedLocomotion;
  const lamarck::EvaluationResult r = simulator.evaluateOne(spider.brain, task);
  ASSERT_TRUE(r.stable);
  ASSERT_GE(r.core_positions.size(), 2U);
  const auto& first = r.core_positions.front();
  const auto& last = r.core_positions.back();
  EXPECT_NEAR(r.fitness, std::hypot(last[0] - first[0], last[1] - first[1]), 1e-12);
  EXPECT_GT(r.fitness, 0.0);
  task.kind = TaskKind::kDirectedLocomotion;
  const lamarck::EvaluationResult d = simulator.evaluateOne(spider.brain, task);
  ASSERT_TRUE(d.stable);
  EXPECT_LE(d.fitness, std::hypot(d.core_positions.back()[0], d.core_positions.back()[1]) + 1e-9);
}
