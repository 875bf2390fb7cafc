#include "lamarck_core/locomotion.hpp"

#include <cmath>
#include <stdexcept>

namespace lamarck {

namespace {

Vec2 displacement(const std::vector<Vec2>& samples) {
  if (samples.empty()) {
    throw std::invalid_argument("fitness: the path has no samples");
  }
  return Vec2{samples.back().x - samples.front().x, samples.back().y - samples.front().y};
}

double pathLength(const std::vector<Vec2>& samples) {
  double length = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    length += std::hypot(samples[i].x - samples[i - 1].x, samples[i].y - samples[i - 1].y);
  }
  return length;
}

}  // namespace

double undirectedLocomotionFitness(const std::vector<Vec2>& samples) {
  const Vec2 d = displacement(samples);
  return std::hypot(d.x, d.y);
}

double directedLocomotionFitness(const std::vector<Vec2>& samples, double heading, double lateral_penalty) {
  const Vec2 d = displacement(samples);
  const double ux = std::cos(heading);
  const double uy = std::sin(heading);
  const double along = d.x * ux + d.y * uy;
  const double across = d.x * uy - d.y * ux;
  return along - lateral_penalty * std::fabs(across);
}

FitnessResult taskFitness(const std::vector<Vec2>& samples, const TaskConfig& task) {
  FitnessResult result;
  switch (task.kind) {
    case TaskKind::kPointNavigation:
      return pointNavigationFitness(samples, task);
    case TaskKind::kUndirectedLocomotion:
      result.fitness = undirectedLocomotionFitness(samples);
      break;
    case TaskKind::kDirectedLocomotion:
      result.fitness = directedLocomotionFitness(samples, task.heading, task.lateral_penalty);
      break;
  }
  result.path_length = pathLength(samples);
  return result;
}

}  // namespace lamarck
