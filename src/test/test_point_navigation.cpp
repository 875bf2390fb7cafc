#include <gtest/gtest.h>

#include <cmath>

#include "lamarck_core/point_navigation.hpp"

using lamarck::TaskConfig;
using lamarck::Vec2;

namespace {

/// Straight segments from `from` to `to`, `steps` samples (the start excluded).
void walk(std::vector<Vec2>& path, const Vec2& to, int steps) {
  const Vec2 from = path.back();
  for (int i = 1; i <= steps; ++i) {
    const double f = static_cast<double>(i) / steps;
    path.push_back(Vec2{from.x + f * (to.x - from.x), from.y + f * (to.y - from.y)});
  }
}

double degrees(double d) { return d * M_PI / 180.0; }

}  // namespace

TEST(Steering, FactorAtKeyAngles) {
  EXPECT_DOUBLE_EQ(lamarck::steeringFactor(0.0, 7.0), 1.0);
  EXPECT_NEAR(lamarck::steeringFactor(degrees(10), 7.0), std::pow(170.0 / 180.0, 7), 1e-12);
  EXPECT_NEAR(lamarck::steeringFactor(degrees(30), 7.0), std::pow(150.0 / 180.0, 7), 1e-12);
  EXPECT_NEAR(lamarck::steeringFactor(degrees(45), 7.0), std::pow(0.75, 7), 1e-12);
  EXPECT_NEAR(lamarck::steeringFactor(-degrees(45), 7.0), std::pow(0.75, 7), 1e-12);
  EXPECT_NEAR(lamarck::steeringFactor(degrees(180), 7.0), 0.0, 1e-12);
}

TEST(Steering, AngleIsWrapped) {
  // From the origin toward (1, -1) (at -45 degrees) while having moved toward +y (90 degrees):
  // 135 degrees.
  EXPECT_NEAR(lamarck::steeringAngle({0, 1}, {0, 0}, {1, -1}), degrees(135), 1e-12);
  // Moved toward -x (180) with the target at -45: 225 wraps to -135.
  EXPECT_NEAR(lamarck::steeringAngle({-1, 0}, {0, 0}, {1, -1}), degrees(-135), 1e-12);
  const double theta = lamarck::steeringAngle({-1, 0.001}, {0, 0}, {-1, -0.001});
  EXPECT_GE(theta, -M_PI);
  EXPECT_LT(theta, M_PI);
}

TEST(Steering, SlowsTheSideOfTheTurn) {
  TaskConfig task;
  lamarck::Steering steering(task);
  double left = 0.0;
  double right = 0.0;
  // Heading straight at P1: no slowing.
  steering.update({0.1, -0.1}, left, right);
  EXPECT_DOUBLE_EQ(left, 1.0);
  EXPECT_DOUBLE_EQ(right, 1.0);
  // Drifted left of the line to P1 (theta > 0): the right joints are slowed.
  steering.update({0.2, 0.0}, left, right);
  EXPECT_DOUBLE_EQ(left, 1.0);
  EXPECT_NEAR(right, std::pow(0.75, 7), 1e-12);
  // Reaching P1 switches to P2 with P1 as the waypoint.
  steering.update({1.05, -0.95}, left, right);
  EXPECT_EQ(steering.nextTarget(), 1);
}

TEST(Fitness, ShortestPathThroughBothTargets) {
  TaskConfig task;
  std::vector<Vec2> path{{0, 0}};
  // Steps of a quarter leg: the first sample inside each target's box is the target itself.
  walk(path, {1, -1}, 4);
  walk(path, {0, -2}, 4);
  const auto result = lamarck::pointNavigationFitness(path, task);
  EXPECT_EQ(result.targets_reached, 2);
  EXPECT_EQ(result.reached_at, (std::vector<int>{4, 8}));
  EXPECT_NEAR(result.fitness, 2.0 * std::sqrt(2.0) - 0.1 * 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(result.fitness, 2.546, 5e-4);
}

TEST(Fitness, RobotThatNeverMovesScoresZero) {
  TaskConfig task;
  const std::vector<Vec2> path(201, Vec2{0.0, 0.0});
  const auto result = lamarck::pointNavigationFitness(path, task);
  EXPECT_EQ(result.targets_reached, 0);
  EXPECT_DOUBLE_EQ(result.fitness, 0.0);
}

TEST(Fitness, OnlyTheFirstTargetReached) {
  TaskConfig task;
  std::vector<Vec2> path{{0, 0}};
  walk(path, {1, -1}, 20);      // reaches P1 exactly at sample 20
  walk(path, {0.5, -1.5}, 10);  // then half way to P2
  const auto result = lamarck::pointNavigationFitness(path, task);
  ASSERT_EQ(result.targets_reached, 1);
  // P1 is reached at the first sample inside its 0.1 box, before sample 20.
  const int s = result.reached_at[0];
  EXPECT_LT(s, 20);
  double reached = 0.0;
  double rest = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double step = std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
    (static_cast<int>(i) <= s ? reached : rest) += step;
  }
  const double expected = std::sqrt(2.0) - 0.1 * reached + (std::sqrt(2.0) - std::sqrt(0.5)) - 0.1 * rest;
  EXPECT_NEAR(result.fitness, expected, 1e-12);
}

TEST(Fitness, WalkingAwayIsNegative) {
  TaskConfig task;
  std::vector<Vec2> path{{0, 0}};
  walk(path, {-1, 1}, 10);
  const auto result = lamarck::pointNavigationFitness(path, task);
  EXPECT_NEAR(result.fitness, std::sqrt(2.0) - std::sqrt(8.0) - 0.1 * std::sqrt(2.0), 1e-12);
}

TEST(Fitness, RejectsEmptyPath) {
  EXPECT_THROW(lamarck::pointNavigationFitness({}, TaskConfig{}), std::invalid_argument);
}
