// The point-navigation task of the paper: steering toward a sequence of targets, and the
// fitness computed from the core's sampled path (docs/reference.md, "Fitness").
#pragma once

#include <vector>

#include "lamarck_core/config.hpp"

namespace lamarck {

/// theta = atan2(p - w_prev) - atan2(target - w_prev), wrapped to [-pi, pi): the angle between
/// the direction travelled from the last waypoint and the direction from that waypoint to the
/// target.
double steeringAngle(const Vec2& position, const Vec2& previous_waypoint, const Vec2& target);

/// g = ((pi - |theta|) / pi) ^ exponent: 1 when heading straight at the target, 0 when away.
double steeringFactor(double theta, double exponent);

/// True when p lies inside the box of half side `tolerance` around the target.
bool targetReached(const Vec2& position, const Vec2& target, double tolerance);

struct FitnessResult {
  double fitness = 0.0;
  int targets_reached = 0;
  std::vector<int> reached_at;  ///< sample index at which each reached target was reached
  double path_length = 0.0;     ///< length of the whole sampled path
};

/// Fitness of a sampled path (eq. 5 of the paper, as the paper's code computes it):
/// F = sum_{i<=k} d_i - w L_reached, plus (d_{k+1} - |P_{k+1} - p_T|) - w L_rest when k < N.
/// samples[0] is the start; throws std::invalid_argument when there are no samples.
FitnessResult pointNavigationFitness(const std::vector<Vec2>& samples, const TaskConfig& task);

/// Steering state during one evaluation: which target is next and which waypoint was last. For
/// directed locomotion it steers toward the heading as seen from the start; for undirected
/// locomotion it never steers.
class Steering {
 public:
  explicit Steering(const TaskConfig& task) : task_(task) {}

  /// Updates the reached targets from the core's position; returns the factor for the left
  /// joints and for the right joints (one of them is 1).
  void update(const Vec2& core, double& left_factor, double& right_factor);
  int nextTarget() const { return next_; }

 private:
  const TaskConfig& task_;
  int next_ = 0;
  Vec2 previous_{0.0, 0.0};
};

}  // namespace lamarck
