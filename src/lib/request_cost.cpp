#include "lamarck_core/request_cost.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "lamarck_core/revde.hpp"
#include "lamarck_core/simulator.hpp"

namespace lamarck {

double stepsPerEvaluation(double duration, double timestep) {
  if (!(duration > 0.0) || !(timestep > 0.0)) {
    return 0.0;
  }
  return std::ceil(duration / timestep);
}

double learningEvaluations(const RevdeConfig& revde, bool records_motion) {
  return revdeEvaluationBudget(revde) + (records_motion ? 1.0 : 0.0);
}

double learningSteps(const Config& config, double duration, bool records_motion) {
  return learningEvaluations(config.revde, records_motion) * stepsPerEvaluation(duration, config.physics.timestep);
}

double runEvaluations(const Config& config) {
  const double bodies = static_cast<double>(config.evolution.population) +
                        static_cast<double>(config.evolution.generations - 1) * config.evolution.offspring;
  return bodies * learningEvaluations(config.revde, config.recording.motion_rate > 0.0);
}

std::string checkStepLimit(double steps, double limit, const std::string& what, const std::string& parameter) {
  if (steps <= limit) {
    return "";
  }
  std::ostringstream out;
  out.precision(3);
  out << what << " takes " << steps << " physics steps; this server takes at most " << limit << " (" << parameter
      << ")";
  return out.str();
}

double measureStepsPerSecond(const Body& body, const std::vector<double>& weights, const Config& config,
                             double seconds) {
  const Simulator simulator(body, config);
  TaskConfig task = config.task;
  task.duration = std::min(task.duration, seconds);
  const auto start = std::chrono::steady_clock::now();
  simulator.evaluateOne(weights, task);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  return took.count() > 0.0 ? stepsPerEvaluation(task.duration, config.physics.timestep) / took.count() : 0.0;
}

}  // namespace lamarck
