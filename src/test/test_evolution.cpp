#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <string>

#include "evolution_test_helpers.hpp"
#include "lamarck_core/cpg.hpp"
#include "lamarck_core/evolution.hpp"
#include "lamarck_core/tree_edit_distance.hpp"

using lamarck::Config;
using lamarck::Evolution;
using lamarck::EvolutionMode;
using lamarck::LearningResult;
using lamarck_test::learnWithTwin;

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
using Learning = LearningResult (*)(const lamarck::Individual&);

Evolution runAll(EvolutionMode mode, std::uint64_t seed, bool reverse_order, const Config& config = smallConfig(),
                 Learning learn = fakeLearning) {
  Evolution evolution(config, mode, seed);
  while (!evolution.done()) {
    std::vector<std::uint32_t> ids = evolution.breed();
    if (reverse_order) {
      std::reverse(ids.begin(), ids.end());
    }
    for (std::uint32_t id : ids) {
      learnWithTwin(evolution, id, learn(evolution.individual(id)));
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
  // keep 3 of 6: the two at 2.0, the later first (index 3, then 1), then 1.5 (index 4); then 2 newborns.
  EXPECT_EQ(lamarck::survivorIndices(old, 2, 3), (std::vector<std::size_t>{3, 1, 4, 6, 7}));
  EXPECT_EQ(lamarck::survivorIndices(old, 0, 10).size(), 6U);
}

TEST(SurvivorSelection, OnEqualFitnessTheLaterIndividualSurvives) {
  // Bodies without hinges all score 0: of four at 0 with room for two, the last two stay, as
  // the original's reversed stable argsort keeps them.
  const std::vector<double> old{0.0, 0.0, 0.0, 0.0, 1.0};
  EXPECT_EQ(lamarck::survivorIndices(old, 0, 3), (std::vector<std::size_t>{4, 3, 2}));
  EXPECT_EQ(lamarck::nonSurvivors(old, 3), (std::vector<std::size_t>{0, 1}));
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
    const lamarck::Individual& expected = lamarck::fitterParent(first, second, lamarck::ParentFitness::kBeforeLearning);
    EXPECT_GE(expected.result.fitness_before, std::min(first.result.fitness_before, second.result.fitness_before));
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
  EXPECT_EQ(&lamarck::fitterParent(run.individual(0), run.individual(0), lamarck::ParentFitness::kBeforeLearning),
            &run.individual(0));
}

TEST(Inheritance, BrainParentRuleDecidesWhenTheTwoFitnessesDisagree) {
  Evolution evolution(smallConfig(), EvolutionMode::kDarwinian, 1);
  const std::vector<std::uint32_t> ids = evolution.breed();
  lamarck::Individual first = evolution.individual(ids[0]);
  lamarck::Individual second = evolution.individual(ids[1]);
  first.result.fitness_before = 0.9;  // the better newborn ...
  first.result.fitness_after = 1.0;
  second.result.fitness_before = 0.1;  // ... the better learner
  second.result.fitness_after = 2.0;
  EXPECT_EQ(&lamarck::fitterParent(first, second, lamarck::ParentFitness::kBeforeLearning), &first);
  EXPECT_EQ(&lamarck::fitterParent(first, second, lamarck::ParentFitness::kAfterLearning), &second);
  EXPECT_EQ(&lamarck::fitterParent(second, first, lamarck::ParentFitness::kBeforeLearning), &first);
  EXPECT_EQ(&lamarck::fitterParent(second, first, lamarck::ParentFitness::kAfterLearning), &second);
  second.result.fitness_before = first.result.fitness_before;
  EXPECT_EQ(&lamarck::fitterParent(first, second, lamarck::ParentFitness::kBeforeLearning), &first);  // ties: the first
}

TEST(Inheritance, EachRuleHoldsInAWholeRun) {
  for (const lamarck::ParentFitness rule :
       {lamarck::ParentFitness::kBeforeLearning, lamarck::ParentFitness::kAfterLearning}) {
    Config config = smallConfig();
    config.evolution.brain_parent = rule;
    config.brain.mutation_probability = 0.0;  // the newborn's brain is its parent's, unchanged
    // Learning that helps some newborns much more than others, so that the two fitnesses rank
    // parents differently.
    const Learning uneven = [](const lamarck::Individual& born) {
      LearningResult r = fakeLearning(born);
      if (r.learned) {
        r.fitness_after = r.fitness_before + 1.0 + 2.0 * std::cos(7.0 * r.weights.front());
      }
      return r;
    };
    const Evolution run = runAll(EvolutionMode::kDarwinian, 21, false, config, uneven);
    int disagreeing = 0;
    for (const auto& [id, born] : run.individuals()) {
      if (born.parents.empty()) {
        continue;
      }
      const lamarck::Individual& first = run.individual(born.parents[0]);
      const lamarck::Individual& second = run.individual(born.parents[1]);
      EXPECT_TRUE(born.brain == lamarck::fitterParent(first, second, rule).brain)
          << lamarck::enumName(rule) << " " << id;
      const bool before_says_first = first.result.fitness_before >= second.result.fitness_before;
      const bool after_says_first = first.fitness() >= second.fitness();
      disagreeing += before_says_first != after_says_first ? 1 : 0;
    }
    EXPECT_GT(disagreeing, 0) << "the run never tested a disagreement";
  }
}

TEST(Selection, DistinctParentsNeverRepeatAnIndividual) {
  lamarck::Rng rng(9);
  const std::vector<double> fitness{3.0, 1.0, 2.0};
  int same_without = 0;
  for (int k = 0; k < 2000; ++k) {
    const auto [a, b] = lamarck::selectParents(fitness, 2, true, rng);
    EXPECT_NE(a, b);
    const auto [c, d] = lamarck::selectParents(fitness, 2, false, rng);
    same_without += c == d ? 1 : 0;
  }
  // Without the rule the fittest wins both tournaments with probability (5/9)^2 alone.
  EXPECT_GT(same_without, 500);
  EXPECT_THROW(lamarck::selectParents({1.0}, 2, true, rng), std::invalid_argument);
  Config config = smallConfig();
  const Evolution run = runAll(EvolutionMode::kLamarckian, 4, false, config);
  for (const auto& [id, born] : run.individuals()) {
    if (!born.parents.empty()) {
      EXPECT_NE(born.parents[0], born.parents[1]) << id;
    }
  }
}

TEST(BodyInheritance, FirstParentCrossoverCopiesTheFirstWinner) {
  Config config = smallConfig();
  config.cppn.crossover = lamarck::CppnCrossover::kFirstParent;
  config.evolution.mutation_probability = 0.0;
  const Evolution run = runAll(EvolutionMode::kLamarckian, 8, false, config);
  int checked = 0;
  for (const auto& [id, born] : run.individuals()) {
    if (born.parents.empty()) {
      continue;
    }
    EXPECT_TRUE(born.body_genome == run.individual(born.parents[0]).body_genome) << id;
    ++checked;
  }
  EXPECT_EQ(checked, 12);
  // NEAT crossover, always on and without mutation, recombines: some newborn is neither parent.
  config.cppn.crossover = lamarck::CppnCrossover::kNeat;
  config.evolution.crossover_probability = 1.0;
  const Evolution mixed = runAll(EvolutionMode::kLamarckian, 8, false, config);
  int recombined = 0;
  for (const auto& [id, born] : mixed.individuals()) {
    if (!born.parents.empty() && !(born.body_genome == mixed.individual(born.parents[0]).body_genome) &&
        !(born.body_genome == mixed.individual(born.parents[1]).body_genome)) {
      ++recombined;
    }
  }
  EXPECT_GT(recombined, 0);
}

TEST(BodyInheritance, MutationProbabilityOneMutatesEveryNewborn) {
  Config config = smallConfig();
  config.cppn.crossover = lamarck::CppnCrossover::kFirstParent;
  config.evolution.mutation_probability = 1.0;
  config.cppn.mutation_operator = lamarck::CppnMutationOperator::kUniform;  // every mutation changes the genome
  const Evolution run = runAll(EvolutionMode::kLamarckian, 8, false, config);
  for (const auto& [id, born] : run.individuals()) {
    if (!born.parents.empty()) {
      EXPECT_FALSE(born.body_genome == run.individual(born.parents[0]).body_genome) << id;
    }
  }
}

TEST(BodyInheritance, MultiNeatsSevereNoOpLeavesSomeNewbornsWithTheFirstParentsGenome) {
  Config config = smallConfig();
  config.cppn.crossover = lamarck::CppnCrossover::kFirstParent;
  config.evolution.mutation_probability = 1.0;
  config.cppn.severe_mutation_prob = 1.0;  // every weight mutation is the no-op
  config.cppn.add_neuron_prob = config.cppn.add_link_prob = config.cppn.remove_link_prob = 0.0;
  config.cppn.mutate_activation_prob = 0.0;
  const Evolution run = runAll(EvolutionMode::kLamarckian, 8, false, config);
  int newborns = 0;
  for (const auto& [id, born] : run.individuals()) {
    if (!born.parents.empty()) {
      ++newborns;
      EXPECT_TRUE(born.body_genome == run.individual(born.parents[0]).body_genome) << id;
    }
  }
  EXPECT_GT(newborns, 0);
}

TEST(Inheritance, DarwinianInitialWriteBackIsTheOriginalsLeak) {
  for (bool leak : {false, true}) {
    Config config = smallConfig();
    config.evolution.darwinian_initial_write_back = leak;
    const Evolution run = runAll(EvolutionMode::kDarwinian, 13, false, config);
    int learned = 0;
    for (const auto& [id, born] : run.individuals()) {
      if (!born.result.learned) {
        continue;
      }
      ++learned;
      const lamarck::CpgLayout layout = lamarck::CpgLayout::fromBody(born.body, config.cpg.neighbour_distance);
      const std::vector<double> genotype = born.brain.read(layout);
      const bool written_back = genotype == born.result.weights;
      EXPECT_EQ(written_back, leak && born.generation == 0) << "leak " << leak << ", individual " << id;
      if (!written_back) {
        EXPECT_EQ(genotype, born.inherited) << id;
      }
    }
    EXPECT_GT(learned, 8);
  }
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
      learnWithTwin(evolution, id, result);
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

TEST(Inheritance, AFractionMovesTheReadGenesByExactlyThatFraction) {
  for (double fraction : {0.0, 0.25, 0.5, 1.0}) {
    Config config = smallConfig();
    config.evolution.inheritance = lamarck::InheritanceRule::kFraction;
    config.evolution.inheritance_amount = fraction;
    Evolution evolution(config, EvolutionMode::kLamarckian, 11);
    int learned = 0;
    for (std::uint32_t id : evolution.breed()) {
      const lamarck::BrainGenotype born = evolution.individual(id).brain;
      const LearningResult result = fakeLearning(evolution.individual(id));
      learnWithTwin(evolution, id, result);
      const lamarck::Individual& after = evolution.individual(id);
      const lamarck::CpgLayout layout = lamarck::CpgLayout::fromBody(after.body, config.cpg);
      std::set<std::size_t> read_genes;
      for (const auto& key : layout.parameterKeys()) {
        read_genes.insert(born.flatIndex(key));
      }
      const std::vector<double> now = after.brain.read(layout);
      EXPECT_EQ(now, lamarck::blendWeights(after.inherited, result.weights, fraction)) << id;
      for (std::size_t k = 0; k < now.size(); ++k) {
        // fakeLearning moves every weight by 0.25: the genes move by the fraction of it.
        EXPECT_NEAR(now[k] - after.inherited[k], fraction * 0.25, 1e-12) << id;
      }
      for (std::size_t g = 0; g < born.values().size(); ++g) {
        if (read_genes.count(g) == 0 || fraction == 0.0) {
          EXPECT_EQ(born.values()[g], after.brain.values()[g]) << "gene " << g << " of individual " << id;
        }
      }
      EXPECT_EQ(after.written_back, result.learned ? fraction : 0.0);
      learned += result.learned ? 1 : 0;
    }
    EXPECT_GT(learned, 0);
  }
}

TEST(Inheritance, AProbabilityWritesBackWholeBrainsThatShareOfTheTime) {
  Config config = smallConfig();
  config.evolution.population = 300;
  config.evolution.inheritance = lamarck::InheritanceRule::kProbability;
  config.evolution.inheritance_amount = 0.3;
  const auto firstGeneration = [&config](Evolution& evolution) {
    std::vector<double> written;
    for (std::uint32_t id : evolution.breed()) {
      const LearningResult result = fakeLearning(evolution.individual(id));
      learnWithTwin(evolution, id, result);
      const lamarck::Individual& after = evolution.individual(id);
      if (!result.learned) {
        continue;
      }
      const std::vector<double> now = after.brain.read(lamarck::CpgLayout::fromBody(after.body, config.cpg));
      EXPECT_TRUE(after.written_back == 1.0 || after.written_back == 0.0) << id;
      EXPECT_EQ(now, after.written_back == 1.0 ? result.weights : after.inherited) << id;
      written.push_back(after.written_back);
    }
    return written;
  };
  Evolution a(config, EvolutionMode::kLamarckian, 5);
  Evolution b(config, EvolutionMode::kLamarckian, 5);
  const std::vector<double> written = firstGeneration(a);
  EXPECT_EQ(firstGeneration(b), written);  // the same seed draws the same newborns
  ASSERT_GT(written.size(), 100U);
  double share = 0.0;
  for (double w : written) {
    share += w / static_cast<double>(written.size());
  }
  // Binomial: 3.5 standard errors of a share of 0.3 over 100 or more newborns is below 0.17.
  EXPECT_NEAR(share, 0.3, 3.5 * std::sqrt(0.3 * 0.7 / static_cast<double>(written.size())));
}

TEST(Inheritance, TheDialIsReadAndCheckedWithTheConfiguration) {
  const Config parsed = lamarck::parseConfig("evolution: {inheritance: probability, inheritance_amount: 0.5}");
  EXPECT_EQ(parsed.evolution.inheritance, lamarck::InheritanceRule::kProbability);
  EXPECT_EQ(parsed.evolution.inheritance_amount, 0.5);
  EXPECT_EQ(lamarck::parseConfig(lamarck::configToYaml(parsed)).evolution.inheritance,
            lamarck::InheritanceRule::kProbability);
  EXPECT_THROW(lamarck::parseConfig("evolution: {inheritance_amount: 1.5}"), std::runtime_error);
  EXPECT_THROW(lamarck::parseConfig("evolution: {inheritance: half}"), std::runtime_error);
  // The default is the paper's Lamarckian write-back: the learned weights, whole.
  EXPECT_EQ(Config().evolution.inheritance, lamarck::InheritanceRule::kFraction);
  EXPECT_EQ(Config().evolution.inheritance_amount, 1.0);
}

TEST(Evolution, SameSeedSameRunInAnyResultOrder) {
  for (EvolutionMode mode : {EvolutionMode::kLamarckian, EvolutionMode::kDarwinian, EvolutionMode::kFixedBodyLamarckian,
                             EvolutionMode::kFixedBodyDarwinian}) {
    const Evolution a = runAll(mode, 42, false);
    const Evolution b = runAll(mode, 42, true);
    expectSameRun(a, b);
    EXPECT_EQ(a.individuals().size(), 8U + 3U * 4U);
  }
  const Evolution a = runAll(EvolutionMode::kLamarckian, 42, false);
  const Evolution c = runAll(EvolutionMode::kLamarckian, 43, false);
  EXPECT_FALSE(a.individual(0).body_genome == c.individual(0).body_genome);
}

TEST(Evolution, FixedBodyControlsKeepEveryInitialBodyOnce) {
  const Evolution main_run = runAll(EvolutionMode::kLamarckian, 5, false);
  for (EvolutionMode mode : {EvolutionMode::kFixedBodyLamarckian, EvolutionMode::kFixedBodyDarwinian}) {
    const Evolution run = runAll(mode, 5, false);
    // The initial population is the main run's with the same seed: bodies and brains.
    std::vector<lamarck::CppnGenome> initial;
    for (const auto& [id, born] : run.individuals()) {
      if (born.generation == 0) {
        EXPECT_TRUE(born.body_genome == main_run.individual(id).body_genome) << id;
        EXPECT_TRUE(born.inherited == main_run.individual(id).inherited) << id;
        initial.push_back(born.body_genome);
      }
    }
    ASSERT_EQ(initial.size(), 8U);
    // Replay the generations: after each, the population holds every initial body exactly once.
    std::map<std::uint32_t, std::vector<std::uint32_t>> by_generation;
    for (const auto& [id, born] : run.individuals()) {
      by_generation[born.generation].push_back(id);
    }
    ASSERT_EQ(by_generation.size(), 4U);
    for (const auto& [generation, ids] : by_generation) {
      for (std::uint32_t id : ids) {
        const auto& genome = run.individual(id).body_genome;
        EXPECT_TRUE(std::any_of(initial.begin(), initial.end(),
                                [&genome](const lamarck::CppnGenome& g) { return g == genome; }))
            << "generation " << generation << ", individual " << id;
      }
    }
    std::vector<bool> seen(initial.size(), false);
    for (std::uint32_t id : run.population()) {
      const auto& genome = run.individual(id).body_genome;
      for (std::size_t k = 0; k < initial.size(); ++k) {
        if (!seen[k] && initial[k] == genome) {
          seen[k] = true;
          break;
        }
      }
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), true), 8) << "the final population lost an initial body";
  }
}

TEST(Evolution, FixedBodyPopulationIsAPermutationOfTheInitialBodiesEveryGeneration) {
  Evolution evolution(smallConfig(), EvolutionMode::kFixedBodyDarwinian, 3);
  std::multiset<std::string> initial;
  const auto bodies = [&evolution]() {
    std::multiset<std::string> keys;
    for (std::uint32_t id : evolution.population()) {
      std::string key;
      for (const auto& spec : evolution.individual(id).body.specs()) {
        key += std::to_string(spec.type) + "," + std::to_string(spec.rotation) + "," + std::to_string(spec.parent) +
               "," + std::to_string(spec.slot) + ";";
      }
      keys.insert(key);
    }
    return keys;
  };
  while (!evolution.done()) {
    for (std::uint32_t id : evolution.breed()) {
      learnWithTwin(evolution, id, fakeLearning(evolution.individual(id)));
    }
    evolution.select();
    if (initial.empty()) {
      initial = bodies();
    } else {
      EXPECT_EQ(bodies(), initial) << "generation " << evolution.completedGenerations() - 1;
    }
  }
  EXPECT_EQ(lamarck::nonSurvivors({0.5, 2.0, -1.0, 2.0}, 2), (std::vector<std::size_t>{0, 2}));
}

TEST(Evolution, PopulationIsTheBestOldPlusOffspring) {
  Evolution evolution(smallConfig(), EvolutionMode::kDarwinian, 2);
  for (std::uint32_t id : evolution.breed()) {
    learnWithTwin(evolution, id, fakeLearning(evolution.individual(id)));
  }
  const auto first = evolution.select();
  EXPECT_EQ(first.population.size(), 8U);
  const std::vector<std::uint32_t> old = evolution.population();
  const std::vector<std::uint32_t> newborns = evolution.breed();
  for (std::uint32_t id : newborns) {
    learnWithTwin(evolution, id, fakeLearning(evolution.individual(id)));
  }
  const auto second = evolution.select();
  ASSERT_EQ(second.population.size(), 8U);
  std::vector<std::uint32_t> best_old = old;
  // Fittest first; on ties the later member of the population first.
  std::vector<std::size_t> rank(old.size());
  std::iota(rank.begin(), rank.end(), 0);
  std::sort(rank.begin(), rank.end(), [&](std::size_t a, std::size_t b) {
    const double fa = evolution.individual(old[a]).fitness();
    const double fb = evolution.individual(old[b]).fitness();
    return fa > fb || (fa == fb && a > b);
  });
  for (std::size_t k = 0; k < old.size(); ++k) {
    best_old[k] = old[rank[k]];
  }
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
  EXPECT_THROW(lamarck::parseEvolutionMode("fixed_body"), std::invalid_argument);
  EXPECT_EQ(lamarck::parseEvolutionMode("fixed_body_darwinian"), EvolutionMode::kFixedBodyDarwinian);
}

TEST(Morphology, RecordedMeasuresFollowTheBodies) {
  Evolution evolution(smallConfig(), EvolutionMode::kLamarckian, 17);
  std::vector<lamarck::GenerationSummary> summaries;
  while (!evolution.done()) {
    for (std::uint32_t id : evolution.breed()) {
      learnWithTwin(evolution, id, fakeLearning(evolution.individual(id)));
    }
    summaries.push_back(evolution.select());
  }
  for (const auto& [id, born] : evolution.individuals()) {
    EXPECT_EQ(born.traits.module_count, static_cast<int>(born.body.size())) << id;
    EXPECT_DOUBLE_EQ(born.traits.symmetry, lamarck::morphologicalTraits(born.body).symmetry) << id;
    if (born.parents.empty()) {
      EXPECT_EQ(born.tree_distance_to_parent, -1);
      continue;
    }
    const lamarck::Individual& first = evolution.individual(born.parents[0]);
    const lamarck::Individual& second = evolution.individual(born.parents[1]);
    const lamarck::Individual& fitter = second.fitness() > first.fitness() ? second : first;
    EXPECT_EQ(born.tree_distance_to_parent, lamarck::bodyTreeEditDistance(born.body, fitter.body)) << id;
  }
  EXPECT_TRUE(std::isnan(summaries[0].mean_tree_distance_to_parent));
  for (const auto& summary : summaries) {
    std::vector<const lamarck::Body*> bodies;
    double size = 0.0;
    for (std::uint32_t id : summary.population) {
      bodies.push_back(&evolution.individual(id).body);
      size += static_cast<double>(evolution.individual(id).body.size());
    }
    EXPECT_DOUBLE_EQ(summary.diversity, lamarck::morphologicalDiversity(bodies));
    EXPECT_NEAR(summary.mean_traits.size, size / static_cast<double>(bodies.size()), 1e-12);
  }
  EXPECT_GT(summaries.back().diversity, 0.0);
}

TEST(Morphology, DiversityOfTheFixedBodyControlNeverChanges) {
  Evolution evolution(smallConfig(), EvolutionMode::kFixedBodyLamarckian, 17);
  std::vector<double> diversity;
  while (!evolution.done()) {
    for (std::uint32_t id : evolution.breed()) {
      learnWithTwin(evolution, id, fakeLearning(evolution.individual(id)));
    }
    diversity.push_back(evolution.select().diversity);
  }
  for (double d : diversity) {
    EXPECT_NEAR(d, diversity.front(), 1e-12);
  }
  // Hand-made: a lone core and a core with one brick are 1 apart; the mean over three bodies
  // {core, core, core+brick} is (0 + 1 + 1) / 3.
  const lamarck::Body core = lamarck::Body::fromSpecs({{0, 0, -1, 0}}, 10);
  const lamarck::Body brick = lamarck::Body::fromSpecs({{0, 0, -1, 0}, {1, 0, 0, 0}}, 10);
  EXPECT_DOUBLE_EQ(lamarck::morphologicalDiversity({&core, &core, &brick}), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(lamarck::morphologicalDiversity({&core}), 0.0);
}
