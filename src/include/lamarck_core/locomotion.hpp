// The locomotion tasks beside the paper's point navigation (task.kind; docs/reference.md,
// "task"): their fitness from the core's sampled path, and the fitness of any kind.
#pragma once

#include <vector>

#include "lamarck_core/config.hpp"
#include "lamarck_core/point_navigation.hpp"

namespace lamarck {

/// Undirected locomotion: F = |p_T - p_0|, the distance between the core's first and last
/// samples in the ground plane, whatever the path between. Throws std::invalid_argument for a
/// path without samples.
double undirectedLocomotionFitness(const std::vector<Vec2>& samples);

/// Directed locomotion toward heading phi, u = (cos phi, sin phi), d = p_T - p_0:
/// F = d . u - lateral_penalty |d x u|, the progress along the heading less the drift across it.
/// Throws std::invalid_argument for a path without samples.
double directedLocomotionFitness(const std::vector<Vec2>& samples, double heading, double lateral_penalty);

/// The fitness of `task.kind` (point navigation: pointNavigationFitness, with its targets; the
/// locomotion kinds reach no target).
FitnessResult taskFitness(const std::vector<Vec2>& samples, const TaskConfig& task);

}  // namespace lamarck
