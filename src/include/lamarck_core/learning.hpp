// Lifetime learning of one newborn: RevDE on the CPG weights of its body (Algorithm 1 of the
// paper, the learning loop). The simulation is a callback, so that batches can be evaluated in
// process, on one sim server or spread over many.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/simulator.hpp"

namespace lamarck {

/// Evaluates a batch of weight vectors on the body being learned, one result per vector.
using ResultEvaluator = std::function<std::vector<EvaluationResult>(const std::vector<std::vector<double>>&)>;

struct LearningOutcome {
  bool learned = false;         ///< false for a body without hinges: nothing to learn
  std::vector<double> weights;  ///< the best vector found (the inherited one when not learned)
  double fitness_before = 0.0;  ///< fitness of the unchanged inherited vector
  double fitness_after = 0.0;   ///< fitness of the best vector
  int evaluations = 0;
  std::vector<double> best_fitness_history;  ///< best fitness after each RevDE iteration
  EvaluationResult best;                     ///< the best vector's evaluation (its trajectory)
};

/// Learns a brain for `body` from the inherited weights. A body without hinges cannot move:
/// its fitness is 0 and it is not learned (as the paper's code did). Throws
/// std::invalid_argument for inherited weights of the wrong length.
LearningOutcome learnBrain(const Body& body, const std::vector<double>& inherited, std::uint64_t seed,
                           const Config& config, const ResultEvaluator& evaluate);

/// An evaluator that simulates in this process with `threads` workers.
ResultEvaluator inProcessEvaluator(const Simulator& simulator, const TaskConfig& task, int threads);

}  // namespace lamarck
