// Tests of environments that change (evolution.environment_schedule, evolution.hpp): which
// environment each generation gets under each schedule, the random schedule's reproducibility
// and separate stream, and survivors kept or evaluated again when the environment changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "evolution_test_helpers.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/evolution.hpp"

using lamarck::Config;
using lamarck::EnvironmentSchedule;
using lamarck::Evolution;
using lamarck::EvolutionMode;
using lamarck_test::learnWithTwin;

namespace {

lamarck::EnvironmentConfig slope(double angle) {
  lamarck::EnvironmentConfig e;
  e.kind = lamarck::EnvironmentKind::kSlope;
  e.angle = angle;
  return e;
}

Config scheduled(EnvironmentSchedule schedule, int period, std::size_t environments) {
  Config c;
  c.evolution.population = 8;
  c.evolution.offspring = 4;
  c.evolution.generations = 5;
  c.evolution.environment_schedule = schedule;
  c.evolution.environment_period = period;
  for (std::size_t k = 0; k < environments; ++k) {
    c.evolution.environments.push_back(slope(0.1 * static_cast<double>(k)));
  }
  return c;
}

std::vector<std::uint32_t> indices(const Config& c, std::uint64_t seed, std::uint32_t generations) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t g = 0; g < generations; ++g) {
    out.push_back(lamarck::environmentIndex(c.evolution, seed, g));
  }
  return out;
}

/// Learning stand-in: a fitness from the inherited weights, the weights themselves "learned".
lamarck::LearningResult fakeLearning(const lamarck::Individual& born) {
  lamarck::LearningResult r;
  r.learned = !born.inherited.empty();
  r.weights = born.inherited;
  double score = 0.0;
  for (std::size_t i = 0; i < r.weights.size(); ++i) {
    score += std::sin(r.weights[i] * static_cast<double>(i + 1));
  }
  r.fitness_before = r.learned ? score / static_cast<double>(r.weights.size()) : 0.0;
  r.fitness_after = r.fitness_before + 0.5;
  return r;
}

void learnAll(Evolution& evolution, const std::vector<std::uint32_t>& ids) {
  for (std::uint32_t id : ids) {
    learnWithTwin(evolution, id, fakeLearning(evolution.individual(id)));
  }
}

std::string validationError(const Config& c) {
  try {
    lamarck::validateConfig(c);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(EnvironmentSchedule, StaticSwitchAndAlternateGiveEachGenerationItsEnvironment) {
  const Config still;
  EXPECT_EQ(indices(still, 1, 4), (std::vector<std::uint32_t>{0, 0, 0, 0}));
  EXPECT_TRUE(lamarck::environmentOf(still, 1, 3) == still.environment);
  const Config change = scheduled(EnvironmentSchedule::kSwitch, 3, 2);
  EXPECT_EQ(indices(change, 1, 6), (std::vector<std::uint32_t>{0, 0, 0, 1, 1, 1}));
  EXPECT_DOUBLE_EQ(lamarck::generationConfig(change, 1, 2).environment.angle, 0.0);
  EXPECT_DOUBLE_EQ(lamarck::generationConfig(change, 1, 3).environment.angle, 0.1);
  const Config alternate = scheduled(EnvironmentSchedule::kAlternate, 2, 3);
  EXPECT_EQ(indices(alternate, 1, 8), (std::vector<std::uint32_t>{0, 0, 1, 1, 2, 2, 0, 0}));
  const Config every = scheduled(EnvironmentSchedule::kAlternate, 1, 2);
  EXPECT_EQ(indices(every, 1, 4), (std::vector<std::uint32_t>{0, 1, 0, 1}));
}

TEST(EnvironmentSchedule, RandomIsReproducibleFromTheSeedAndHoldsForAPeriod) {
  const Config c = scheduled(EnvironmentSchedule::kRandom, 1, 3);
  const std::vector<std::uint32_t> a = indices(c, 7, 60);
  EXPECT_EQ(indices(c, 7, 60), a);
  EXPECT_NE(indices(c, 8, 60), a);
  const std::set<std::uint32_t> seen(a.begin(), a.end());
  EXPECT_EQ(seen, (std::set<std::uint32_t>{0, 1, 2}));
  // With a period of 3, blocks of three generations share their draw.
  const Config blocks = scheduled(EnvironmentSchedule::kRandom, 3, 3);
  const std::vector<std::uint32_t> b = indices(blocks, 7, 30);
  for (std::size_t g = 0; g < b.size(); ++g) {
    EXPECT_EQ(b[g], b[g - g % 3]) << g;
  }
}

TEST(EnvironmentSchedule, TheDrawsDisturbNoOtherStreamOfTheRun) {
  // A run whose environments are drawn breeds the same individuals as a static run of the same
  // seed when fitness does not depend on the world (survivors keep their fitness).
  Evolution still(scheduled(EnvironmentSchedule::kStatic, 1, 0), EvolutionMode::kLamarckian, 5);
  Evolution drawn(scheduled(EnvironmentSchedule::kRandom, 1, 3), EvolutionMode::kLamarckian, 5);
  while (!still.done()) {
    const std::vector<std::uint32_t> a = still.breed();
    const std::vector<std::uint32_t> b = drawn.breed();
    ASSERT_EQ(a, b);
    learnAll(still, a);
    learnAll(drawn, b);
    EXPECT_EQ(still.select().population, drawn.select().population);
  }
  for (const auto& [id, individual] : still.individuals()) {
    EXPECT_EQ(individual.inherited, drawn.individual(id).inherited) << id;
    EXPECT_EQ(individual.parents, drawn.individual(id).parents) << id;
  }
}

TEST(EnvironmentSchedule, SurvivorsAreEvaluatedAgainWhenTheEnvironmentChanges) {
  Config c = scheduled(EnvironmentSchedule::kSwitch, 2, 2);
  c.evolution.survivors_in_new_environment = lamarck::SurvivorsInNewEnvironment::kReevaluate;
  Evolution evolution(c, EvolutionMode::kDarwinian, 3);
  for (int g = 0; g < 2; ++g) {
    EXPECT_TRUE(evolution.survivorsToReevaluate().empty()) << g;  // gen 0 and 1: the same world
    learnAll(evolution, evolution.breed());
    const lamarck::GenerationSummary summary = evolution.select();
    EXPECT_EQ(summary.environment, 0U);
    EXPECT_FALSE(summary.survivors_reevaluated);
  }
  // Generation 2 is in the second environment: the whole population first.
  const std::vector<std::uint32_t> survivors = evolution.survivorsToReevaluate();
  EXPECT_EQ(survivors, evolution.population());
  EXPECT_THROW(evolution.breed(), std::logic_error);
  EXPECT_THROW(evolution.setReevaluated(9999, 1.0), std::invalid_argument);
  for (std::size_t k = 0; k < survivors.size(); ++k) {
    evolution.setReevaluated(survivors[k], -1.0 - static_cast<double>(k));
  }
  EXPECT_THROW(evolution.setReevaluated(survivors[0], 1.0), std::invalid_argument);
  EXPECT_TRUE(evolution.survivorsToReevaluate().empty());
  EXPECT_DOUBLE_EQ(evolution.individual(survivors[1]).fitness(), -2.0);
  EXPECT_DOUBLE_EQ(evolution.individual(survivors[1]).result.fitness_after,
                   fakeLearning(evolution.individual(survivors[1])).fitness_after);  // the record stays
  const std::vector<std::uint32_t> newborns = evolution.breed();
  learnAll(evolution, newborns);
  const lamarck::GenerationSummary changed = evolution.select();
  EXPECT_EQ(changed.environment, 1U);
  EXPECT_TRUE(changed.survivors_reevaluated);
  EXPECT_EQ(changed.reevaluated, survivors);
  ASSERT_EQ(changed.reevaluated_fitness.size(), survivors.size());
  EXPECT_DOUBLE_EQ(changed.reevaluated_fitness[3], -4.0);
  // Survivor selection keeps the best half of the old population by the new fitnesses (-1 to
  // -4 of the first four re-evaluated), whatever their fitness before.
  ASSERT_EQ(survivors.size(), 8U);
  const auto kept = [&](std::uint32_t id) {
    return std::find(changed.population.begin(), changed.population.end(), id) != changed.population.end();
  };
  for (std::size_t k = 0; k < survivors.size(); ++k) {
    EXPECT_EQ(kept(survivors[k]), k < 4) << k;
  }
  // Generation 3 stays in the second environment: nothing to evaluate again.
  EXPECT_TRUE(evolution.survivorsToReevaluate().empty());
}

TEST(EnvironmentSchedule, SurvivorsKeepTheirFitnessWhenTheRunSaysSo) {
  const Config c = scheduled(EnvironmentSchedule::kAlternate, 1, 2);
  Evolution evolution(c, EvolutionMode::kLamarckian, 3);
  for (int g = 0; g < 3; ++g) {
    EXPECT_TRUE(evolution.survivorsToReevaluate().empty());
    learnAll(evolution, evolution.breed());
    const lamarck::GenerationSummary summary = evolution.select();
    EXPECT_EQ(summary.environment, static_cast<std::uint32_t>(g % 2));
    EXPECT_FALSE(summary.survivors_reevaluated);
  }
  for (const auto& [id, individual] : evolution.individuals()) {
    EXPECT_FALSE(individual.reevaluated_fitness.has_value()) << id;
  }
}

TEST(EnvironmentSchedule, BadSchedulesAreErrorsNamingTheKey) {
  Config c = scheduled(EnvironmentSchedule::kSwitch, 0, 2);
  EXPECT_NE(validationError(c).find("evolution.environment_period"), std::string::npos);
  c = scheduled(EnvironmentSchedule::kSwitch, 2, 1);
  EXPECT_NE(validationError(c).find("evolution.environments: 1 environment must list 2"), std::string::npos);
  c = scheduled(EnvironmentSchedule::kRandom, 1, 0);
  EXPECT_NE(validationError(c).find("evolution.environments"), std::string::npos);
  c = scheduled(EnvironmentSchedule::kAlternate, 1, 1);
  EXPECT_NE(validationError(c).find("at least 2"), std::string::npos);
  c = scheduled(EnvironmentSchedule::kStatic, 1, 2);
  EXPECT_NE(validationError(c).find("static"), std::string::npos);
  c = scheduled(EnvironmentSchedule::kAlternate, 1, 2);
  c.evolution.environments[1].amplitude = -0.5;
  EXPECT_NE(validationError(c).find("evolution.environments[1].amplitude"), std::string::npos);
  c = scheduled(EnvironmentSchedule::kAlternate, 1, 2);
  c.environment = slope(0.2);
  EXPECT_NE(validationError(c).find("environment must be left out with a schedule other than static"),
            std::string::npos);
  // As YAML: the list's entries are sections of their own, with their own unknown keys.
  const Config parsed = lamarck::parseConfig(
      "evolution: {environment_schedule: switch, environment_period: 4, survivors_in_new_environment: reevaluate,\n"
      "            environments: [{kind: flat}, {kind: rough, seed: 3, amplitude: 0.02}]}");
  ASSERT_EQ(parsed.evolution.environments.size(), 2U);
  EXPECT_EQ(parsed.evolution.environments[1].seed, 3U);
  EXPECT_EQ(parsed.evolution.survivors_in_new_environment, lamarck::SurvivorsInNewEnvironment::kReevaluate);
  EXPECT_EQ(lamarck::parseConfig(lamarck::configToYaml(parsed)).evolution.environments[1],
            parsed.evolution.environments[1]);
  try {
    lamarck::parseConfig("evolution: {environment_schedule: alternate, environments: [{kind: flat}, {bumps: 1}]}");
    ADD_FAILURE() << "an unknown key in an environment of the list was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("evolution.environments[1].bumps"), std::string::npos) << e.what();
  }
  EXPECT_THROW(lamarck::parseConfig("evolution: {environment_schedule: sometimes}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("evolution: {survivors_in_new_environment: forget}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("evolution: {environment_schedule: random, environments: []}"), std::runtime_error);
}
