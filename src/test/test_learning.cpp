// Tests of lifetime learning (learning.hpp) with an evaluator of plain arithmetic: the budget,
// the fitness before and after, the best vector and its evaluation, seeds, and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "lamarck_core/cpg.hpp"
#include "lamarck_core/learning.hpp"
#include "lamarck_core/revde.hpp"

using lamarck::Body;
using lamarck::Config;
using lamarck::EvaluationResult;
using lamarck::LearningOutcome;
using lamarck::ModuleSpec;

namespace {

constexpr int kCore = static_cast<int>(lamarck::ModuleType::kCore);
constexpr int kBrick = static_cast<int>(lamarck::ModuleType::kBrick);
constexpr int kHinge = static_cast<int>(lamarck::ModuleType::kHinge);

/// A core with two hinges in a row at its front and a brick at its back.
Body twoHinges() {
  return Body::fromSpecs({ModuleSpec{kCore, 0, -1, 0}, ModuleSpec{kHinge, 0, 0, 0}, ModuleSpec{kHinge, 1, 1, 0},
                          ModuleSpec{kBrick, 0, 0, 2}},
                         10);
}

Body noHinges() { return Body::fromSpecs({ModuleSpec{kCore, 0, -1, 0}, ModuleSpec{kBrick, 0, 0, 0}}, 10); }

/// The fitness the fake simulator gives a vector: highest (0) at w = (1, 1, ...).
double score(const std::vector<double>& w) {
  double sum = 0.0;
  for (double x : w) {
    sum -= (x - 1.0) * (x - 1.0);
  }
  return sum;
}

/// Evaluates by score() and counts the vectors it was given.
struct CountingEvaluator {
  int vectors = 0;
  int batches = 0;
  std::vector<EvaluationResult> operator()(const std::vector<std::vector<double>>& batch) {
    ++batches;
    std::vector<EvaluationResult> results;
    for (const auto& w : batch) {
      ++vectors;
      EvaluationResult r;
      r.fitness = score(w);
      r.final_position = {w.front(), 0.0, 0.0};  // tells the evaluations apart
      results.push_back(r);
    }
    return results;
  }
};

Config smallConfig() {
  Config config;
  config.revde.population = 6;
  config.revde.iterations = 5;
  return config;
}

std::vector<double> inheritedFor(const Body& body, const Config& config) {
  const auto count = lamarck::CpgLayout::fromBody(body, config.cpg).parameterCount();
  std::vector<double> w;
  for (int i = 0; i < count; ++i) {
    w.push_back(-0.5 + 0.1 * i);
  }
  return w;
}

}  // namespace

TEST(Learning, SpendsTheBudgetAndNeverEndsWorseThanTheInheritedBrain) {
  const Config config = smallConfig();
  const Body body = twoHinges();
  const std::vector<double> inherited = inheritedFor(body, config);
  CountingEvaluator counter;
  const LearningOutcome outcome =
      lamarck::learnBrain(body, inherited, 7, config, [&counter](const auto& batch) { return counter(batch); });
  EXPECT_TRUE(outcome.learned);
  EXPECT_EQ(outcome.evaluations, lamarck::revdeEvaluationBudget(config.revde));
  EXPECT_EQ(counter.vectors, outcome.evaluations);
  EXPECT_EQ(counter.batches, config.revde.iterations);
  EXPECT_EQ(outcome.fitness_before, score(inherited));
  EXPECT_GT(outcome.fitness_after, outcome.fitness_before);  // the inherited brain is far from the optimum
  // The best vector is the one that scored fitness_after, and its evaluation is kept with it.
  EXPECT_EQ(score(outcome.weights), outcome.fitness_after);
  EXPECT_EQ(outcome.best.fitness, outcome.fitness_after);
  EXPECT_EQ(outcome.best.final_position[0], outcome.weights.front());
  ASSERT_EQ(outcome.best_fitness_history.size(), static_cast<std::size_t>(config.revde.iterations));
  for (std::size_t k = 1; k < outcome.best_fitness_history.size(); ++k) {
    EXPECT_GE(outcome.best_fitness_history[k], outcome.best_fitness_history[k - 1]) << k;
  }
  EXPECT_EQ(outcome.best_fitness_history.back(), outcome.fitness_after);
}

TEST(Learning, TheSameSeedLearnsTheSameAndAnotherSeedOtherwise) {
  const Config config = smallConfig();
  const Body body = twoHinges();
  const std::vector<double> inherited = inheritedFor(body, config);
  const auto learn = [&](std::uint64_t seed) {
    CountingEvaluator counter;
    return lamarck::learnBrain(body, inherited, seed, config, [&counter](const auto& batch) { return counter(batch); });
  };
  const LearningOutcome a = learn(3);
  const LearningOutcome b = learn(3);
  const LearningOutcome c = learn(4);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_EQ(a.best_fitness_history, b.best_fitness_history);
  EXPECT_NE(a.weights, c.weights);
}

TEST(Learning, ABodyWithoutHingesIsNotLearnedNorSimulated) {
  const Config config = smallConfig();
  int calls = 0;
  const LearningOutcome outcome = lamarck::learnBrain(noHinges(), {}, 1, config, [&calls](const auto&) {
    ++calls;
    return std::vector<EvaluationResult>{};
  });
  EXPECT_FALSE(outcome.learned);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(outcome.evaluations, 0);
  EXPECT_EQ(outcome.fitness_before, 0.0);
  EXPECT_EQ(outcome.fitness_after, 0.0);
  EXPECT_TRUE(outcome.weights.empty());
  EXPECT_THROW(lamarck::learnBrain(noHinges(), {1.0}, 1, config, nullptr), std::invalid_argument);
}

TEST(Learning, RefusesWrongWeightsAndAnEvaluatorThatLosesResults) {
  const Config config = smallConfig();
  const Body body = twoHinges();
  std::vector<double> inherited = inheritedFor(body, config);
  CountingEvaluator counter;
  const auto evaluate = [&counter](const auto& batch) { return counter(batch); };
  std::vector<double> short_by_one(inherited.begin(), inherited.end() - 1);
  EXPECT_THROW(lamarck::learnBrain(body, short_by_one, 1, config, evaluate), std::invalid_argument);
  std::vector<double> not_finite = inherited;
  not_finite[0] = std::nan("");
  EXPECT_THROW(lamarck::learnBrain(body, not_finite, 1, config, evaluate), std::invalid_argument);
  EXPECT_EQ(counter.vectors, 0);
  const auto loses_one = [&counter](const std::vector<std::vector<double>>& batch) {
    std::vector<EvaluationResult> results = counter(batch);
    results.pop_back();
    return results;
  };
  EXPECT_THROW(lamarck::learnBrain(body, inherited, 1, config, loses_one), std::runtime_error);
}
