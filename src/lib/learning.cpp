#include "lamarck_core/learning.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "lamarck_core/revde.hpp"

namespace lamarck {

LearningOutcome learnBrain(const Body& body, const std::vector<double>& inherited, std::uint64_t seed,
                           const Config& config, const ResultEvaluator& evaluate) {
  LearningOutcome outcome;
  outcome.weights = inherited;
  if (body.hinges().empty()) {
    if (!inherited.empty()) {
      throw std::invalid_argument("a body without hinges has no CPG weights, but " + std::to_string(inherited.size()) +
                                  " were given");
    }
    return outcome;  // fitness 0, not learned, no evaluation
  }
  const CpgLayout layout = CpgLayout::fromBody(body, config.cpg);
  const std::string problem = checkWeights(layout, inherited);
  if (!problem.empty()) {
    throw std::invalid_argument("inherited weights: " + problem);
  }
  RevDE revde(config.revde, inherited, seed);
  double best_seen = -std::numeric_limits<double>::infinity();
  while (!revde.done()) {
    const std::vector<std::vector<double>>& batch = revde.candidates();
    std::vector<EvaluationResult> results = evaluate(batch);
    if (results.size() != batch.size()) {
      throw std::runtime_error("the evaluator returned " + std::to_string(results.size()) + " results for " +
                               std::to_string(batch.size()) + " vectors");
    }
    std::vector<double> fitness;
    fitness.reserve(results.size());
    for (std::size_t k = 0; k < results.size(); ++k) {
      fitness.push_back(results[k].fitness);
      // Keep the evaluation of the best vector; on ties the earlier one, as RevDE's selection does.
      if (std::isfinite(results[k].fitness) && results[k].fitness > best_seen) {
        best_seen = results[k].fitness;
        outcome.best = std::move(results[k]);
      }
    }
    revde.tell(fitness);
  }
  const RevdeResult result = revde.result();
  outcome.learned = true;
  outcome.weights = result.best_weights;
  outcome.fitness_before = result.fitness_before;
  outcome.fitness_after = result.best_fitness;
  outcome.evaluations = result.evaluations;
  outcome.best_fitness_history = result.best_fitness_history;
  return outcome;
}

ResultEvaluator inProcessEvaluator(const Simulator& simulator, const TaskConfig& task, int threads) {
  return [&simulator, task, threads](const std::vector<std::vector<double>>& batch) {
    return simulator.evaluate(batch, task, threads);
  };
}

}  // namespace lamarck
