// The outer evolution loop of the paper (Algorithm 1), without the learning itself: breeding,
// inheritance, selection. Learning happens outside (through the Learn service, many at once);
// its results come back through setLearned in any order.
//
// Generation 0 is the initial population of random genotypes (the same for every mode with one
// seed); every later generation breeds `offspring` newborns from the current population:
//   - two binary tournaments (with replacement) on fitness after learning pick two parents,
//     distinct individuals with evolution.distinct_parents;
//   - body: with cppn.crossover "neat", NEAT crossover of the parents (with
//     crossover_probability, else a copy of the fitter parent's genome); with "first_parent",
//     the first winner's genome; then a CPPN mutation (with mutation_probability). In the
//     fixed-body controls, the body of an old individual that survivor selection drops;
//   - brain: the genotype of the parent with the better fitness before or after learning
//     (evolution.brain_parent; ties: the first parent), mutated;
// and survivor selection keeps the best (population - offspring) of the old population plus
// every newborn. Lamarckian: the learned weights are written back into the newborn's brain
// genotype; Darwinian: the genotype stays as it was born (but for the initial population with
// evolution.darwinian_initial_write_back).
//
// Every random draw comes from a stream seeded by (run seed, generation, newborn, purpose), and
// breeding happens in id order, so a run with the same seed gives the same individuals whatever
// the order in which learning results arrive.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lamarck_core/body.hpp"
#include "lamarck_core/brain_genotype.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/cppn_genome.hpp"
#include "lamarck_core/morphology.hpp"
#include "lamarck_core/random.hpp"

namespace lamarck {

/// The two systems, and the paper's fixed-body control of each: brains evolve (with the same
/// inheritance) on the initial bodies of the main runs, each body kept once in every generation.
enum class EvolutionMode { kLamarckian, kDarwinian, kFixedBodyLamarckian, kFixedBodyDarwinian };

/// "lamarckian", "darwinian", "fixed_body_lamarckian" or "fixed_body_darwinian"; throws
/// std::invalid_argument otherwise.
EvolutionMode parseEvolutionMode(const std::string& name);
std::string evolutionModeName(EvolutionMode mode);
bool isFixedBody(EvolutionMode mode);
/// True when learned weights are written back into the genotype (Lamarckian inheritance).
bool isLamarckian(EvolutionMode mode);
/// The genes a body reads after a partial write-back: inherited + fraction x (learned - inherited)
/// for each weight, and the learned weights themselves at fraction 1. Throws
/// std::invalid_argument for vectors of different lengths.
std::vector<double> blendWeights(const std::vector<double>& inherited, const std::vector<double>& learned,
                                 double fraction);

/// What learning made of a newborn.
struct LearningResult {
  bool learned = false;
  std::vector<double> weights;
  double fitness_before = 0.0;
  double fitness_after = 0.0;
  int evaluations = 0;
  std::vector<double> learning_curve;
};

struct Individual {
  std::uint32_t id = 0;
  std::uint32_t generation = 0;
  std::vector<std::uint32_t> parents;
  CppnGenome body_genome;
  BrainGenotype brain;  ///< the genotype passed on (after write-back when Lamarckian)
  Body body;
  std::vector<double> inherited;  ///< CPG weights read from the brain genotype at birth
  MorphologicalTraits traits;     ///< of the body (morphology.hpp)
  /// Tree edit distance (type and rotation labels, tree_edit_distance.hpp) between this body
  /// and the body of its fitter parent (fitness after learning; ties: the first); -1 without
  /// parents.
  int tree_distance_to_parent = -1;
  /// The fraction of the learned change written back into `brain` (evolution.inheritance): 0
  /// when nothing was (Darwinian, or not learned), 1 when the learned weights were written whole.
  double written_back = 0.0;
  bool has_result = false;
  LearningResult result;
  /// The fitness of its learned brain evaluated again in a later generation's environment
  /// (evolution.survivors_in_new_environment "reevaluate"); none while it keeps its own.
  std::optional<double> reevaluated_fitness;
  /// The CPG weights of its inheritance twin, as its body reads them: the brain it would have
  /// been born with had its brain parent's learned change been handled the other way, with the
  /// same mutation noise (flippedBrain). Empty when it has none: generation 0, a body without
  /// hinges, or evolution.inheritance_twin off.
  std::vector<double> twin;
  /// Whether the twin lacks the brain parent's learned change (it was written into the parent's
  /// genotype, so the newborn has it) rather than adds it.
  bool twin_lacks_change = false;
  /// The fitness of the twin weights on its body, once evaluated.
  std::optional<double> twin_fitness;
  /// The fitness selection uses: after learning, or from the latest re-evaluation.
  double fitness() const { return reevaluated_fitness.value_or(result.fitness_after); }
  bool hasTwin() const { return !twin.empty(); }
  /// The inheritance gain: fitness with the brain parent's learned change minus fitness without
  /// it (fitness_before - twin when the twin lacks it, twin - fitness_before when it adds it).
  /// Throws std::logic_error before the twin's fitness is known.
  double inheritanceGain() const;
};

/// The brain genotype `parent` would pass on had its learned change been handled the other way:
/// when its change was written back (written_back > 0), its genotype at birth (its inherited
/// weights written again at the cells it wrote); when not, its genotype with its learned weights
/// written whole (the twin of a Darwinian newborn, or of one whose Lamarckian parent wrote
/// nothing by evolution.inheritance). Its own genotype when it learned nothing.
BrainGenotype flippedBrain(const Individual& parent, const CpgConfig& cpg);

struct GenerationSummary {
  std::uint32_t index = 0;
  std::vector<std::uint32_t> population;
  std::vector<std::uint32_t> offspring;
  double best_fitness = 0.0;
  double mean_fitness = 0.0;
  double median_fitness = 0.0;
  double mean_fitness_before = 0.0;
  double mean_learning_delta = 0.0;
  /// Morphological diversity: the mean tree edit distance over all pairs of the population.
  double diversity = 0.0;
  /// The traits averaged over the population.
  MorphologicalTraits mean_traits;
  /// Mean tree_distance_to_parent of the offspring (NaN for the initial population).
  double mean_tree_distance_to_parent = 0.0;
  /// The generation's environment: its index in evolution.environments (0 when static).
  std::uint32_t environment = 0;
  /// Whether the old population was evaluated again in this generation's environment before it
  /// bred, and the ids and fitnesses that gave.
  bool survivors_reevaluated = false;
  std::vector<std::uint32_t> reevaluated;
  std::vector<double> reevaluated_fitness;
};

/// The index in evolution.environments of generation `generation`'s environment under
/// evolution.environment_schedule (0 for "static", whose world is the section environment);
/// "random" draws from a stream of the run's seed (RandomPurpose::kEnvironment) per block of
/// evolution.environment_period generations, disturbing no other stream.
std::uint32_t environmentIndex(const EvolutionConfig& evolution, std::uint64_t seed, std::uint32_t generation);
/// The environment of a generation.
const EnvironmentConfig& environmentOf(const Config& config, std::uint64_t seed, std::uint32_t generation);
/// The configuration a generation's newborns learn and are evaluated with: `config` with its
/// environment section replaced by the generation's environment.
Config generationConfig(const Config& config, std::uint64_t seed, std::uint32_t generation);

/// A k-tournament with replacement: k random members, the fittest wins (ties: the first drawn).
/// Returns an index into `fitness`.
std::size_t tournament(const std::vector<double>& fitness, int size, Rng& rng);

/// Indices of the survivors: the best `keep` of `old_fitness`, fittest first (ties: the higher
/// index first, as the original code's reversed stable argsort), followed by every offspring,
/// as indices old.size() + j.
std::vector<std::size_t> survivorIndices(const std::vector<double>& old_fitness, std::size_t offspring,
                                         std::size_t keep);

/// Two tournaments; with `distinct`, the second is drawn again until it picks another member
/// than the first. Returns indices into `fitness`.
std::pair<std::size_t, std::size_t> selectParents(const std::vector<double>& fitness, int size, bool distinct,
                                                  Rng& rng);

/// The fitter of two parents by the fitness that `rule` names, ties to the first. The brain
/// comes from the fitter by evolution.brain_parent; NEAT crossover's fitter parent and
/// tree_distance_to_parent use kAfterLearning, the fitness selection uses.
const Individual& fitterParent(const Individual& first, const Individual& second, ParentFitness rule);

/// Indices of the members that survivor selection with `keep` old survivors drops, in
/// population order (the fixed-body control hands their bodies to the newborns).
std::vector<std::size_t> nonSurvivors(const std::vector<double>& fitness, std::size_t keep);

class Evolution {
 public:
  Evolution(const Config& config, EvolutionMode mode, std::uint64_t seed);

  EvolutionMode mode() const { return mode_; }
  std::uint64_t seed() const { return seed_; }
  /// Generations completed so far.
  int completedGenerations() const { return completed_; }
  bool done() const { return completed_ >= config_.evolution.generations; }

  /// Makes the newborns of the next generation (the initial population first) and returns
  /// their ids. Throws std::logic_error while newborns of the last call still await results, or
  /// survivors their re-evaluation.
  std::vector<std::uint32_t> breed();

  /// Before the next generation breeds: the members of the population still to be evaluated
  /// again in its environment, i.e. the whole population when the generation's environment
  /// differs from the previous one's and evolution.survivors_in_new_environment is "reevaluate";
  /// otherwise none.
  std::vector<std::uint32_t> survivorsToReevaluate() const;
  /// Gives a survivor the fitness its learned brain had in the next generation's environment.
  /// Throws std::invalid_argument for an id survivorsToReevaluate does not list.
  void setReevaluated(std::uint32_t id, double fitness);

  /// The seed of a newborn's learning.
  std::uint64_t learningSeed(std::uint32_t id) const;
  /// The fraction of newborn `id`'s learned change that a Lamarckian system writes back
  /// (evolution.inheritance): the amount itself, or 1 or 0 by a draw of the newborn's own stream.
  double writtenBackFraction(std::uint32_t id) const;

  /// Stores a newborn's learning result; Lamarckian: writes the weights back into its brain
  /// genotype. Throws std::invalid_argument for an unknown id or weights of the wrong length.
  void setLearned(std::uint32_t id, const LearningResult& result);

  /// Gives a newborn with a twin (Individual::twin) the fitness of its twin weights. Throws
  /// std::invalid_argument for an id that is no newborn awaiting it.
  void setTwinFitness(std::uint32_t id, double fitness);

  /// After every newborn has a result (and every twin its fitness): survivor selection and the
  /// generation's statistics.
  GenerationSummary select();

  const Individual& individual(std::uint32_t id) const { return individuals_.at(id); }
  const std::map<std::uint32_t, Individual>& individuals() const { return individuals_; }
  const std::vector<std::uint32_t>& population() const { return population_; }

 private:
  Individual makeIndividual(std::uint32_t generation, std::vector<std::uint32_t> parents, CppnGenome body_genome,
                            BrainGenotype brain);
  Rng stream(std::uint64_t generation, std::uint64_t newborn, RandomPurpose purpose) const;
  /// The body genome of a newborn of two parents: crossover (cppn.crossover), then mutation.
  CppnGenome breedBody(const Individual& first, const Individual& second, std::uint64_t generation,
                       std::uint64_t newborn);

  Config config_;
  EvolutionMode mode_;
  std::uint64_t seed_;
  InnovationDatabase innovations_;
  std::map<std::uint32_t, Individual> individuals_;
  std::vector<std::uint32_t> population_;
  std::vector<std::uint32_t> newborns_;
  std::uint32_t next_id_ = 0;
  int completed_ = 0;
  /// The re-evaluations of the generation being bred (survivorsToReevaluate), in order given.
  std::vector<std::uint32_t> reevaluated_;
  std::vector<double> reevaluated_fitness_;
};

}  // namespace lamarck
