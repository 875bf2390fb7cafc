// The inheritance twin of a newborn: its brain had its brain parent's learned change been handled
// the other way (removed where it was written back, added where not), with the same mutation.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "evolution_test_helpers.hpp"
#include "lamarck_core/cpg.hpp"
#include "lamarck_core/evolution.hpp"

using lamarck::Config;
using lamarck::Evolution;
using lamarck::EvolutionMode;
using lamarck::Individual;
using lamarck::LearningResult;
using lamarck_test::learnWithTwin;

namespace {

/// Bodies copied from the first parent without mutation, so that many newborns have the body of
/// their brain parent (the fitter before learning, often the first).
Config copyingConfig() {
  Config c;
  c.evolution.population = 8;
  c.evolution.offspring = 4;
  c.evolution.generations = 5;
  c.cppn.crossover = lamarck::CppnCrossover::kFirstParent;
  c.evolution.mutation_probability = 0.0;
  return c;
}

/// Learning that moves every weight by its own amount, so that a sign error shows.
LearningResult shiftingLearning(const Individual& born) {
  LearningResult r;
  r.learned = !born.inherited.empty();
  r.weights = born.inherited;
  for (std::size_t k = 0; k < r.weights.size(); ++k) {
    r.weights[k] += 0.1 + 0.01 * static_cast<double>(k);
  }
  r.fitness_before = lamarck_test::fakeFitness(born.inherited);
  r.fitness_after = r.learned ? lamarck_test::fakeFitness(r.weights) + 0.5 : 0.0;
  r.evaluations = r.learned ? 40 : 0;
  return r;
}

bool sameBody(const lamarck::Body& a, const lamarck::Body& b) { return a.specs() == b.specs(); }

Evolution runWith(const Config& config, EvolutionMode mode, std::uint64_t seed) {
  Evolution evolution(config, mode, seed);
  while (!evolution.done()) {
    for (std::uint32_t id : evolution.breed()) {
      learnWithTwin(evolution, id, shiftingLearning(evolution.individual(id)));
    }
    evolution.select();
  }
  return evolution;
}

const Individual& brainParentOf(const Evolution& evolution, const Individual& born, const Config& config) {
  return lamarck::fitterParent(evolution.individual(born.parents[0]), evolution.individual(born.parents[1]),
                               config.evolution.brain_parent);
}

/// The newborn's twin against its inherited weights, for a newborn with its brain parent's body:
/// twin = inherited - sign x fraction x (learned - inherited of the parent), to rounding. Where
/// two weights share a genotype cell (stacked hinges), the change is the one written last, as
/// write-back keeps it: taken from the parent's genotype with its learned weights written.
void expectTwinOfSameBody(const Individual& born, const Individual& parent, double sign, double fraction,
                          const Config& config) {
  const lamarck::CpgLayout layout = lamarck::CpgLayout::fromBody(parent.body, config.cpg);
  lamarck::BrainGenotype written = parent.brain;
  written.writeBack(layout, lamarck::blendWeights(parent.inherited, parent.result.weights, fraction));
  const std::vector<double> kept = written.read(layout);
  ASSERT_EQ(born.twin.size(), born.inherited.size());
  ASSERT_EQ(kept.size(), born.inherited.size());
  for (std::size_t k = 0; k < born.twin.size(); ++k) {
    const double change = kept[k] - parent.inherited[k];
    EXPECT_NEAR(born.twin[k], born.inherited[k] - sign * change, 1e-12) << "individual " << born.id << " weight " << k;
  }
}

/// Counts newborns of generation 1 onwards with their brain parent's body, checking each.
int checkSameBodyTwins(const Evolution& evolution, const Config& config, double sign, double fraction) {
  int checked = 0;
  for (const auto& [id, born] : evolution.individuals()) {
    if (born.generation == 0 || !born.hasTwin()) {
      continue;
    }
    const Individual& parent = brainParentOf(evolution, born, config);
    if (!sameBody(parent.body, born.body) || !parent.result.learned) {
      continue;
    }
    expectTwinOfSameBody(born, parent, sign, fraction, config);
    ++checked;
  }
  return checked;
}

}  // namespace

TEST(InheritanceTwin, LamarckianTwinLacksTheParentsWrittenChange) {
  const Config config = copyingConfig();
  const Evolution evolution = runWith(config, EvolutionMode::kLamarckian, 3);
  EXPECT_GT(checkSameBodyTwins(evolution, config, 1.0, 1.0), 3);
}

TEST(InheritanceTwin, DarwinianTwinAddsTheChangeTheParentDidNotWrite) {
  const Config config = copyingConfig();
  const Evolution evolution = runWith(config, EvolutionMode::kDarwinian, 3);
  EXPECT_GT(checkSameBodyTwins(evolution, config, -1.0, 1.0), 3);
}

TEST(InheritanceTwin, APartialWriteBackIsRemovedByItsFraction) {
  Config config = copyingConfig();
  config.evolution.inheritance_amount = 0.5;
  const Evolution evolution = runWith(config, EvolutionMode::kLamarckian, 5);
  EXPECT_GT(checkSameBodyTwins(evolution, config, 1.0, 0.5), 3);
}

TEST(InheritanceTwin, NothingWrittenBackMeansTheTwinAddsTheWholeChange) {
  Config config = copyingConfig();
  config.evolution.inheritance_amount = 0.0;
  const Evolution evolution = runWith(config, EvolutionMode::kLamarckian, 5);
  EXPECT_GT(checkSameBodyTwins(evolution, config, -1.0, 1.0), 3);
}

TEST(InheritanceTwin, TheOriginalsDarwinianLeakIsRemovedInGenerationOne) {
  Config config = copyingConfig();
  config.evolution.darwinian_initial_write_back = true;
  const Evolution evolution = runWith(config, EvolutionMode::kDarwinian, 7);
  int removed = 0;
  int added = 0;
  for (const auto& [id, born] : evolution.individuals()) {
    if (born.generation == 0 || !born.hasTwin()) {
      continue;
    }
    const Individual& parent = brainParentOf(evolution, born, config);
    EXPECT_EQ(born.twin_lacks_change, parent.generation == 0 && parent.result.learned) << id;
    if (sameBody(parent.body, born.body) && parent.result.learned) {
      const bool leaked = parent.generation == 0;
      expectTwinOfSameBody(born, parent, leaked ? 1.0 : -1.0, 1.0, config);
      (leaked ? removed : added) += 1;
    }
  }
  EXPECT_GT(removed, 0);
  EXPECT_GT(added, 0);
}

TEST(InheritanceTwin, CellsTheParentDidNotLearnAreTheNewbornsOwn) {
  Config config;  // the paper's NEAT crossover: most bodies differ from their brain parent's
  config.evolution.population = 8;
  config.evolution.offspring = 4;
  config.evolution.generations = 4;
  for (EvolutionMode mode : {EvolutionMode::kLamarckian, EvolutionMode::kDarwinian}) {
    const Evolution evolution = runWith(config, mode, 11);
    int compared = 0;
    for (const auto& [id, born] : evolution.individuals()) {
      if (!born.hasTwin()) {
        continue;
      }
      const Individual& parent = brainParentOf(evolution, born, config);
      const lamarck::CpgLayout parent_layout = lamarck::CpgLayout::fromBody(parent.body, config.cpg);
      std::set<std::size_t> learned_genes;
      for (const auto& key : parent_layout.parameterKeys()) {
        learned_genes.insert(parent.brain.flatIndex(key));
      }
      const lamarck::CpgLayout layout = lamarck::CpgLayout::fromBody(born.body, config.cpg);
      for (std::size_t k = 0; k < layout.parameterKeys().size(); ++k) {
        if (learned_genes.count(born.brain.flatIndex(layout.parameterKeys()[k])) == 0) {
          EXPECT_EQ(born.twin[k], born.inherited[k]) << "individual " << id << " weight " << k;
          ++compared;
        }
      }
    }
    EXPECT_GT(compared, 0);
  }
}

TEST(InheritanceTwin, OnlyLearnedNewbornsAfterTheInitialGenerationHaveOne) {
  Config config = copyingConfig();
  const Evolution evolution = runWith(config, EvolutionMode::kLamarckian, 13);
  for (const auto& [id, born] : evolution.individuals()) {
    const bool expected = born.generation > 0 && !born.body.hinges().empty();
    EXPECT_EQ(born.hasTwin(), expected) << id;
    EXPECT_EQ(born.twin_fitness.has_value(), expected) << id;
  }
  config.evolution.inheritance_twin = false;
  const Evolution without = runWith(config, EvolutionMode::kLamarckian, 13);
  for (const auto& [id, born] : without.individuals()) {
    EXPECT_FALSE(born.hasTwin()) << id;
  }
}

TEST(InheritanceTwin, TheTwinChangesNoOtherFieldOfAnyIndividual) {
  for (EvolutionMode mode : {EvolutionMode::kLamarckian, EvolutionMode::kDarwinian, EvolutionMode::kFixedBodyLamarckian,
                             EvolutionMode::kFixedBodyDarwinian}) {
    Config with = copyingConfig();
    with.cppn.crossover = lamarck::CppnCrossover::kNeat;
    with.evolution.mutation_probability = 0.8;
    Config without = with;
    without.evolution.inheritance_twin = false;
    const Evolution a = runWith(with, mode, 17);
    const Evolution b = runWith(without, mode, 17);
    ASSERT_EQ(a.individuals().size(), b.individuals().size());
    for (const auto& [id, x] : a.individuals()) {
      const Individual& y = b.individual(id);
      EXPECT_EQ(x.generation, y.generation);
      EXPECT_EQ(x.parents, y.parents) << id;
      EXPECT_TRUE(x.body_genome == y.body_genome) << id;
      EXPECT_TRUE(x.brain == y.brain) << id;
      EXPECT_TRUE(sameBody(x.body, y.body)) << id;
      EXPECT_EQ(x.inherited, y.inherited) << id;
      EXPECT_EQ(x.tree_distance_to_parent, y.tree_distance_to_parent) << id;
      EXPECT_EQ(x.written_back, y.written_back) << id;
      EXPECT_EQ(x.result.weights, y.result.weights) << id;
      EXPECT_EQ(x.result.fitness_before, y.result.fitness_before) << id;
      EXPECT_EQ(x.result.fitness_after, y.result.fitness_after) << id;
    }
    EXPECT_EQ(a.population(), b.population());
  }
}

TEST(InheritanceTwin, TheGainIsFitnessWithTheChangeMinusWithout) {
  const Evolution evolution = runWith(copyingConfig(), EvolutionMode::kLamarckian, 23);
  Individual born = evolution.individual(evolution.population().front());
  born.twin = {0.1};
  born.twin_fitness.reset();
  born.result.fitness_before = 0.3;
  EXPECT_THROW(born.inheritanceGain(), std::logic_error);
  born.twin_fitness = 0.2;
  born.twin_lacks_change = true;  // Lamarckian: the newborn has the change, the twin not
  EXPECT_DOUBLE_EQ(born.inheritanceGain(), 0.1);
  born.twin_lacks_change = false;  // Darwinian: the twin has it
  EXPECT_DOUBLE_EQ(born.inheritanceGain(), -0.1);
}

TEST(InheritanceTwin, SelectionWaitsForTheTwinAndRefusesStrangers) {
  const Config config = copyingConfig();
  Evolution evolution(config, EvolutionMode::kLamarckian, 19);
  for (std::uint32_t id : evolution.breed()) {
    EXPECT_THROW(evolution.setTwinFitness(id, 0.0), std::invalid_argument);  // generation 0 has none
    learnWithTwin(evolution, id, shiftingLearning(evolution.individual(id)));
  }
  evolution.select();
  bool waited = false;
  for (std::uint32_t id : evolution.breed()) {
    evolution.setLearned(id, shiftingLearning(evolution.individual(id)));
    waited = waited || evolution.individual(id).hasTwin();
  }
  ASSERT_TRUE(waited);
  EXPECT_THROW(evolution.select(), std::logic_error);
}
