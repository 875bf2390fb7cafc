// What a request costs in physics steps, so that a server can refuse one that would occupy it
// without bound (a timestep of 1e-9 s, a billion RevDE iterations) before it starts, and an
// experiment can be compared with the paper's before it runs.
#pragma once

#include <string>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"

namespace lamarck {

/// Physics steps of one evaluation: the task's duration T over the timestep dt, rounded up.
/// Doubles throughout: absurd settings must give a large number, never an overflow.
double stepsPerEvaluation(double duration, double timestep);

/// Evaluations of one learning: RevDE's budget (revdeEvaluationBudget, Algorithm 1 of the paper),
/// plus the one that records the best brain's motion when asked to. Throws for settings that
/// validateRevdeConfig refuses.
double learningEvaluations(const RevdeConfig& revde, bool records_motion);

/// Physics steps of one learning of a task of `duration` seconds with `config`'s RevDE and timestep.
double learningSteps(const Config& config, double duration, bool records_motion);

/// Evaluations of a whole run at most (every body learned; one without hinges is not): the
/// population plus (generations - 1) x offspring bodies, each learned as learningEvaluations.
double runEvaluations(const Config& config);

/// An empty string when `steps` is within `limit`, otherwise the refusal: what the request asks
/// for (`what`), the limit and the parameter that sets it.
std::string checkStepLimit(double steps, double limit, const std::string& what, const std::string& parameter);

/// Physics steps per second of one thread simulating `body` with `weights` under `config`,
/// measured here over `seconds` of simulated time (or the task's duration, if shorter).
double measureStepsPerSecond(const Body& body, const std::vector<double>& weights, const Config& config,
                             double seconds);

}  // namespace lamarck
