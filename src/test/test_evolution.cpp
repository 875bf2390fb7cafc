#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "lamarck_core/cpg.hpp"
#include "lamarck_core/evolution.hpp"

using lamarck::Config;
using lamarck::Evolution;
using lamarck::EvolutionMode;
using lamarck::LearningResult;

namespace {

Config smallConfig() {
  Config c;
  c.evolution.population = 8;
  c.evolution.offspring = 4;
  c.evolution.generations = 4;
  return c;
}

/// A stand-in for learning: deterministic in the inherited weights, so every run can be
/// compared bit for bit. "Learned" weights are the inherited ones shifted by 0.25.
LearningResult fakeLearning(const lamarck::Individual& born) {
  LearningResult r;
  r.learned = !born.inherited.empty();
  r.weights = born.inherited;
  double score = 0.0;
  for (std::size_t i = 0; i < r.weights.size(); ++i) {
    score += std::sin(r.weights[i] * static_cast<double>(i + 1));
    r.weights[i] += 0.25;
  }
  r.fitness_before = r.learned ? score / static_cast<double>(r.weights.size()) : 0.0;
  r.fitness_after = r.learned ? r.fitness_before + 0.5 : 0.0;
  r.evaluations = r.learned ? 280 : 0;
  return r;
}

/// Runs a whole evolution, giving results to each generation's newborns in the given order.
Evolution runAll(EvolutionMode mode, std::uint64_t seed, bool reverse_order) {
  Evolution evolution(smallConfig(), mode, seed);
  while (!evolution.done()) {
    std::vector<std::uint32_t> ids = evolution.breed();
    if (reverse_order) {
      std::reverse(ids.begin(), ids.end());
    }
    for (std::uint32_t id : ids) {
      evolution.setLearned(id, fakeLearning(evolution.individual(id)));
    }
    evolution.select();
  }
  return evolution;
}

void expectSameRun(const Evolution& a, const Evolution& b) {
  ASSERT_EQ(a.individuals().size(), b.individuals().size());
  for (const auto& [id, ia] : a.individuals()) {
    const lamarck::Individual& ib = b.individual(id);
    EXPECT_EQ(ia.parents, ib.parents) << id;
    EXPECT_TRUE(ia.body_genome == ib.body_genome) << id;
    EXPECT_TRUE(ia.brain == ib.brain) << id;
    EXPECT_EQ(ia.result.fitness_after, ib.result.fitness_after) << id;
  }
  EXPECT_EQ(a.population(), b.population());
}

}  // namespace

TEST(Tournament, BinaryTournamentFavoursTheFitterByRank) {
  // With replacement, the member of rank r (1 = worst of n) wins with probability (r^2 - (r-1)^2) / n^2.
  const std::vector<double> fitness{0.3, 2.0, -1.0, 1.0};  // ranks 2, 4, 1, 3
  const std::vector<int> rank{2, 4, 1, 3};
  lamarck::Rng rng(3);
  std::vector<int> wins(fitness.size(), 0);
  const int draws = 200000;
  for (int k = 0; k < draws; ++k) {
    ++wins[lamarck::tournament(fitness, 2, rng)];
  }
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    const double expected = (rank[i] * rank[i] - (rank[i] - 1) * (rank[i] - 1)) / 16.0;
    EXPECT_NEAR(static_cast<double>(wins[i]) / draws, expected, 0.005) << i;
  }
}

TEST(Tournament, SizeOneIsUniformAndBadInputThrows) {
  lamarck::Rng rng(1);
  std::set<std::size_t> seen;
  for (int k = 0; k < 200; ++k) {
    seen.insert(lamarck::tournament({5.0, 1.0, 3.0}, 1, rng));
  }
  EXPECT_EQ(seen.size(), 3U);
  EXPECT_THROW(lamarck::tournament({}, 2, rng), std::invalid_argument);
}

TEST(SurvivorSelection, KeepsTheBestOldAndAllOffspring) {
  const std::vector<double> old{0.5, 2.0, -1.0, 2.0, 1.5, 0.0};
  // keep 3 of 6: 2.0 (index 1), 2.0 (index 3, tie broken by index), 1.5 (index 4); then 2 newborns.
  EXPECT_EQ(lamarck::survivorIndices(old, 2, 3), (std::vector<std::size_t>{1, 3, 4, 6, 7}));
  EXPECT_EQ(lamarck::survivorIndices(old, 0, 10).size(), 6U);
}

TEST(Inheritance, BrainComesFromTheFitterParent) {
  const Evolution run = runAll(EvolutionMode::kDarwinian, 7, false);
  int checked = 0;
  for (const auto& [id, born] : run.individuals()) {
    if (born.parents.empty()) {
      continue;
    }
    const lamarck::Individual& first = run.individual(born.parents[0]);
    const lamarck::Individual& second = run.individual(born.parents[1]);
    const lamarck::Individual& expected = lamarck::brainParent(first, second);
    EXPECT_GE(expected.fitness(), std::min(first.fitness(), second.fitness()));
    // Darwinian: the newborn's genotype is the parent's, mutated: most genes differ (p = 0.8),
    // and every gene is within a few sigma of the parent's.
    const auto& child_genes = born.brain.values();
    const auto& parent_genes = expected.brain.values();
    std::size_t changed = 0;
    for (std::size_t g = 0; g < child_genes.size(); ++g) {
      changed += child_genes[g] != parent_genes[g] ? 1U : 0U;
      EXPECT_LT(std::fabs(child_genes[g] - parent_genes[g]), 5.0);
    }
    EXPECT_NEAR(static_cast<double>(changed) / static_cast<double>(child_genes.size()), 0.8, 0.05);
    ++checked;
  }
  EXPECT_EQ(checked, 12);  // 3 generations of 4 newborns
  // Ties go to the first parent.
  EXPECT_EQ(&lamarck::brainParent(run.individual(0), run.individual(0)), &run.individual(0));
}

TEST(Inheritance, LamarckianWritesBackExactlyTheLearnedCells) {
  Config config = smallConfig();
  for (EvolutionMode mode : {EvolutionMode::kLamarckian, EvolutionMode::kDarwinian}) {
    Evolution evolution(config, mode, 11);
    const std::vector<std::uint32_t> ids = evolution.breed();
    int bodies_with_hinges = 0;
    for (std::uint32_t id : ids) {
      const lamarck::BrainGenotype born = evolution.individual(id).brain;
      const LearningResult result = fakeLearning(evolution.individual(id));
      evolution.setLearned(id, result);
      const lamarck::Individual& after = evolution.individual(id);
      const lamarck::CpgLayout layout = lamarck::CpgLayout::fromBody(after.body, config.cpg.neighbour_distance);
      std::set<std::size_t> learned_genes;
      for (const auto& key : layout.parameterKeys()) {
        learned_genes.insert(born.flatIndex(key));
      }
      bodies_with_hinges += learned_genes.empty() ? 0 : 1;
      for (std::size_t g = 0; g < born.values().size(); ++g) {
        const bool differs = born.values()[g] != after.brain.values()[g];
        const bool expect_differ = mode == EvolutionMode::kLamarckian && learned_genes.count(g) > 0;
        EXPECT_EQ(differs, expect_differ) << "gene " << g << " of individual " << id;
      }
      if (mode == EvolutionMode::kLamarckian) {
        EXPECT_EQ(after.brain.read(layout), result.weights);
      } else {
        EXPECT_EQ(after.brain.read(layout), after.inherited);
      }
    }
    EXPECT_GT(bodies_with_hinges, 0);
  }
}

TEST(Evolution, SameSeedSameRunInAnyResultOrder) {
  for (EvolutionMode mode : {EvolutionMode::kLamarckian, EvolutionMode::kDarwinian, EvolutionMode::kFixedBody}) {
    const Evolution a = runAll(mode, 42, false);
    const Evolution b = runAll(mode, 42, true);
    expectSameRun(a, b);
    EXPECT_EQ(a.individuals().size(), 8U + 3U * 4U);
  }
  const Evolution a = runAll(EvolutionMode::kLamarckian, 42, false);
  const Evolution c = runAll(EvolutionMode::kLamarckian, 43, false);
  EXPECT_FALSE(a.individual(0).body_genome == c.individual(0).body_genome);
}

TEST(Evolution, FixedBodyModeNeverChangesABody) {
  const Evolution run = runAll(EvolutionMode::kFixedBody, 5, false);
  std::vector<lamarck::CppnGenome> initial;
  for (const auto& [id, born] : run.individuals()) {
    if (born.generation == 0) {
      initial.push_back(born.body_genome);
    } else {
      const bool from_initial = std::any_of(initial.begin(), initial.end(),
                                            [&born](const lamarck::CppnGenome& g) { return g == born.body_genome; });
      EXPECT_TRUE(from_initial) << id;
      EXPECT_TRUE(born.body_genome ==
                  lamarck::brainParent(run.individual(born.parents[0]), run.individual(born.parents[1])).body_genome);
    }
  }
}

TEST(Evolution, PopulationIsTheBestOldPlusOffspring) {
  Evolution evolution(smallConfig(), EvolutionMode::kDarwinian, 2);
  for (std::uint32_t id : evolution.breed()) {
    evolution.setLearned(id, fakeLearning(evolution.individual(id)));
  }
  const auto first = evolution.select();
  EXPECT_EQ(first.population.size(), 8U);
  const std::vector<std::uint32_t> old = evolution.population();
  const std::vector<std::uint32_t> newborns = evolution.breed();
  for (std::uint32_t id : newborns) {
    evolution.setLearned(id, fakeLearning(evolution.individual(id)));
  }
  const auto second = evolution.select();
  ASSERT_EQ(second.population.size(), 8U);
  std::vector<std::uint32_t> best_old = old;
  std::stable_sort(best_old.begin(), best_old.end(), [&evolution](std::uint32_t a, std::uint32_t b) {
    return evolution.individual(a).fitness() > evolution.individual(b).fitness();
  });
  best_old.resize(4);
  std::vector<std::uint32_t> expected = best_old;
  expected.insert(expected.end(), newborns.begin(), newborns.end());
  EXPECT_EQ(second.population, expected);
  EXPECT_EQ(second.offspring, newborns);
}

TEST(Evolution, RejectsMisuse) {
  Evolution evolution(smallConfig(), EvolutionMode::kLamarckian, 1);
  const auto ids = evolution.breed();
  EXPECT_THROW(evolution.breed(), std::logic_error);
  EXPECT_THROW(evolution.select(), std::logic_error);
  EXPECT_THROW(evolution.setLearned(999, LearningResult{}), std::invalid_argument);
  LearningResult wrong = fakeLearning(evolution.individual(ids[0]));
  wrong.weights.push_back(1.0);
  EXPECT_THROW(evolution.setLearned(ids[0], wrong), std::invalid_argument);
  EXPECT_THROW(lamarck::parseEvolutionMode("baldwinian"), std::invalid_argument);
}
