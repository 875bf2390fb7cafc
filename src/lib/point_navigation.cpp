#include "lamarck_core/point_navigation.hpp"

#include <cmath>
#include <stdexcept>

namespace lamarck {

namespace {

double distance(const Vec2& a, const Vec2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

double pathLength(const std::vector<Vec2>& samples, std::size_t from, std::size_t to) {
  double length = 0.0;
  for (std::size_t i = from + 1; i <= to && i < samples.size(); ++i) {
    length += distance(samples[i], samples[i - 1]);
  }
  return length;
}

}  // namespace

double steeringAngle(const Vec2& position, const Vec2& previous_waypoint, const Vec2& target) {
  const double travelled = std::atan2(position.y - previous_waypoint.y, position.x - previous_waypoint.x);
  const double wanted = std::atan2(target.y - previous_waypoint.y, target.x - previous_waypoint.x);
  double theta = travelled - wanted;
  // Wrap to [-pi, pi).
  theta = std::fmod(theta + M_PI, 2.0 * M_PI);
  if (theta < 0.0) {
    theta += 2.0 * M_PI;
  }
  return theta - M_PI;
}

double steeringFactor(double theta, double exponent) { return std::pow((M_PI - std::fabs(theta)) / M_PI, exponent); }

bool targetReached(const Vec2& position, const Vec2& target, double tolerance) {
  return std::fabs(position.x - target.x) < tolerance && std::fabs(position.y - target.y) < tolerance;
}

FitnessResult pointNavigationFitness(const std::vector<Vec2>& samples, const TaskConfig& task) {
  if (samples.empty()) {
    throw std::invalid_argument("fitness: the path has no samples");
  }
  const std::vector<Vec2>& targets = task.targets;
  const auto n = static_cast<int>(targets.size());
  FitnessResult result;
  std::size_t last = 0;  // sample index s at which the last reached target was reached
  for (std::size_t i = 0; i < samples.size() && result.targets_reached < n; ++i) {
    while (
        result.targets_reached < n &&
        targetReached(samples[i], targets[static_cast<std::size_t>(result.targets_reached)], task.target_tolerance)) {
      result.reached_at.push_back(static_cast<int>(i));
      ++result.targets_reached;
      last = i;
    }
  }
  Vec2 previous{0.0, 0.0};
  for (int i = 0; i < result.targets_reached; ++i) {
    const Vec2& p = targets[static_cast<std::size_t>(i)];
    result.fitness += distance(p, previous);
    previous = p;
  }
  result.fitness -= task.path_penalty * pathLength(samples, 0, last);
  if (result.targets_reached < n) {
    const Vec2& next = targets[static_cast<std::size_t>(result.targets_reached)];
    result.fitness += distance(next, previous) - distance(next, samples.back());
    result.fitness -= task.path_penalty * pathLength(samples, last, samples.size() - 1);
  }
  result.path_length = pathLength(samples, 0, samples.size() - 1);
  return result;
}

void Steering::update(const Vec2& core, double& left_factor, double& right_factor) {
  left_factor = 1.0;
  right_factor = 1.0;
  double theta = 0.0;
  switch (task_.kind) {
    case TaskKind::kUndirectedLocomotion:
      return;  // any direction will do
    case TaskKind::kDirectedLocomotion:
      if (!task_.steering) {
        return;
      }
      // As toward a target: the direction travelled from the start against the heading.
      theta = steeringAngle(core, Vec2{0.0, 0.0}, Vec2{std::cos(task_.heading), std::sin(task_.heading)});
      break;
    case TaskKind::kPointNavigation: {
      const auto n = static_cast<int>(task_.targets.size());
      while (next_ < n && targetReached(core, task_.targets[static_cast<std::size_t>(next_)], task_.target_tolerance)) {
        previous_ = task_.targets[static_cast<std::size_t>(next_)];
        ++next_;
      }
      if (!task_.steering || next_ >= n) {
        return;
      }
      theta = steeringAngle(core, previous_, task_.targets[static_cast<std::size_t>(next_)]);
      break;
    }
  }
  const double g = steeringFactor(theta, task_.steering_exponent);
  // The target lies to the side the robot turns away from: slow the joints on that side.
  if (theta < 0.0) {
    left_factor = g;
  } else {
    right_factor = g;
  }
}

}  // namespace lamarck
