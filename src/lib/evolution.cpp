#include "lamarck_core/evolution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "lamarck_core/cpg.hpp"
#include "lamarck_core/develop.hpp"
#include "lamarck_core/tree_edit_distance.hpp"

namespace lamarck {

namespace {

/// The fitness tournaments and survivor selection use, as a fitterParent rule.
constexpr ParentFitness kSelectionFitness = ParentFitness::kAfterLearning;

}  // namespace

EvolutionMode parseEvolutionMode(const std::string& name) {
  if (name == "lamarckian") {
    return EvolutionMode::kLamarckian;
  }
  if (name == "darwinian") {
    return EvolutionMode::kDarwinian;
  }
  if (name == "fixed_body_lamarckian") {
    return EvolutionMode::kFixedBodyLamarckian;
  }
  if (name == "fixed_body_darwinian") {
    return EvolutionMode::kFixedBodyDarwinian;
  }
  throw std::invalid_argument("unknown evolution mode '" + name +
                              "' (lamarckian, darwinian, fixed_body_lamarckian or fixed_body_darwinian)");
}

bool isFixedBody(EvolutionMode mode) {
  return mode == EvolutionMode::kFixedBodyLamarckian || mode == EvolutionMode::kFixedBodyDarwinian;
}

bool isLamarckian(EvolutionMode mode) {
  return mode == EvolutionMode::kLamarckian || mode == EvolutionMode::kFixedBodyLamarckian;
}

std::string evolutionModeName(EvolutionMode mode) {
  switch (mode) {
    case EvolutionMode::kLamarckian:
      return "lamarckian";
    case EvolutionMode::kDarwinian:
      return "darwinian";
    case EvolutionMode::kFixedBodyLamarckian:
      return "fixed_body_lamarckian";
    case EvolutionMode::kFixedBodyDarwinian:
      return "fixed_body_darwinian";
  }
  return "unknown";
}

std::size_t tournament(const std::vector<double>& fitness, int size, Rng& rng) {
  if (fitness.empty() || size < 1) {
    throw std::invalid_argument("tournament: needs a population and a size of at least 1");
  }
  std::size_t winner = rng.below(fitness.size());
  for (int k = 1; k < size; ++k) {
    const std::size_t challenger = rng.below(fitness.size());
    if (fitness[challenger] > fitness[winner]) {
      winner = challenger;
    }
  }
  return winner;
}

std::vector<std::size_t> survivorIndices(const std::vector<double>& old_fitness, std::size_t offspring,
                                         std::size_t keep) {
  std::vector<std::size_t> order(old_fitness.size());
  std::iota(order.begin(), order.end(), 0);
  // The original's topn reverses a stable ascending argsort: by fitness, the later one first on
  // ties (exact ties are common at 0, the fitness of a body without hinges).
  std::sort(order.begin(), order.end(), [&old_fitness](std::size_t a, std::size_t b) {
    return old_fitness[a] > old_fitness[b] || (old_fitness[a] == old_fitness[b] && a > b);
  });
  order.resize(std::min(keep, order.size()));
  for (std::size_t j = 0; j < offspring; ++j) {
    order.push_back(old_fitness.size() + j);
  }
  return order;
}

std::pair<std::size_t, std::size_t> selectParents(const std::vector<double>& fitness, int size, bool distinct,
                                                  Rng& rng) {
  const std::size_t first = tournament(fitness, size, rng);
  std::size_t second = tournament(fitness, size, rng);
  if (distinct) {
    if (fitness.size() < 2) {
      throw std::invalid_argument("selectParents: two distinct parents need a population of at least 2");
    }
    // Every member wins a tournament with positive probability, so this ends.
    while (second == first) {
      second = tournament(fitness, size, rng);
    }
  }
  return {first, second};
}

const Individual& fitterParent(const Individual& first, const Individual& second, ParentFitness rule) {
  switch (rule) {
    case ParentFitness::kBeforeLearning:
      return second.result.fitness_before > first.result.fitness_before ? second : first;
    case ParentFitness::kAfterLearning:
      return second.fitness() > first.fitness() ? second : first;
  }
  throw std::invalid_argument("fitterParent: an unknown rule");
}

std::vector<std::size_t> nonSurvivors(const std::vector<double>& fitness, std::size_t keep) {
  const std::vector<std::size_t> kept = survivorIndices(fitness, 0, keep);
  std::vector<bool> survives(fitness.size(), false);
  for (std::size_t k : kept) {
    survives[k] = true;
  }
  std::vector<std::size_t> losers;
  for (std::size_t k = 0; k < fitness.size(); ++k) {
    if (!survives[k]) {
      losers.push_back(k);
    }
  }
  return losers;
}

std::uint32_t environmentIndex(const EvolutionConfig& e, std::uint64_t seed, std::uint32_t generation) {
  const auto n = static_cast<std::uint32_t>(e.environments.size());
  const auto period = static_cast<std::uint32_t>(std::max(1, e.environment_period));
  switch (e.environment_schedule) {
    case EnvironmentSchedule::kStatic:
      return 0;
    case EnvironmentSchedule::kSwitch:
      return generation < period ? 0 : 1;
    case EnvironmentSchedule::kAlternate:
      return (generation / period) % n;
    case EnvironmentSchedule::kRandom: {
      Rng rng(deriveSeed(seed, {generation / period, 0, static_cast<std::uint64_t>(RandomPurpose::kEnvironment)}));
      return static_cast<std::uint32_t>(rng.below(n));
    }
  }
  throw std::logic_error("environmentIndex: a schedule without a case");
}

const EnvironmentConfig& environmentOf(const Config& config, std::uint64_t seed, std::uint32_t generation) {
  if (config.evolution.environment_schedule == EnvironmentSchedule::kStatic) {
    return config.environment;
  }
  const std::uint32_t k = environmentIndex(config.evolution, seed, generation);
  if (k >= config.evolution.environments.size()) {
    throw std::invalid_argument("environmentOf: evolution.environments lists too few environments for the schedule");
  }
  return config.evolution.environments[k];
}

Config generationConfig(const Config& config, std::uint64_t seed, std::uint32_t generation) {
  Config c = config;
  c.environment = environmentOf(config, seed, generation);
  return c;
}

Evolution::Evolution(const Config& config, EvolutionMode mode, std::uint64_t seed)
    : config_(config), mode_(mode), seed_(seed) {}

Rng Evolution::stream(std::uint64_t generation, std::uint64_t newborn, RandomPurpose purpose) const {
  return Rng(deriveSeed(seed_, {generation, newborn, static_cast<std::uint64_t>(purpose)}));
}

double Evolution::writtenBackFraction(std::uint32_t id) const {
  const double amount = config_.evolution.inheritance_amount;
  switch (config_.evolution.inheritance) {
    case InheritanceRule::kFraction:
      return amount;
    case InheritanceRule::kProbability: {
      // A stream of its own per newborn: the draw changes no other random choice of the run.
      Rng rng(deriveSeed(seed_, {id, static_cast<std::uint64_t>(RandomPurpose::kInheritance)}));
      return rng.uniform() < amount ? 1.0 : 0.0;
    }
  }
  throw std::logic_error("writtenBackFraction: an inheritance rule without a case");
}

std::vector<double> blendWeights(const std::vector<double>& inherited, const std::vector<double>& learned,
                                 double fraction) {
  if (inherited.size() != learned.size()) {
    throw std::invalid_argument("blendWeights: " + std::to_string(inherited.size()) + " inherited and " +
                                std::to_string(learned.size()) + " learned weights");
  }
  if (fraction == 1.0) {
    return learned;  // exactly the learned weights, as the paper's Lamarckian system writes them
  }
  std::vector<double> blended(inherited.size());
  for (std::size_t k = 0; k < blended.size(); ++k) {
    blended[k] = inherited[k] + fraction * (learned[k] - inherited[k]);
  }
  return blended;
}

double Individual::inheritanceGain() const {
  if (!twin_fitness) {
    throw std::logic_error("inheritanceGain: individual " + std::to_string(id) + " has no twin fitness");
  }
  return twin_lacks_change ? result.fitness_before - *twin_fitness : *twin_fitness - result.fitness_before;
}

BrainGenotype flippedBrain(const Individual& parent, const CpgConfig& cpg) {
  BrainGenotype flipped = parent.brain;
  if (!parent.result.learned) {
    return flipped;
  }
  const CpgLayout layout = CpgLayout::fromBody(parent.body, cpg);
  // The written cells read the inherited weights at birth, so writing them again restores the
  // genotype at birth exactly.
  flipped.writeBack(layout, parent.written_back > 0.0 ? parent.inherited : parent.result.weights);
  return flipped;
}

std::uint64_t Evolution::learningSeed(std::uint32_t id) const {
  return deriveSeed(seed_, {id, static_cast<std::uint64_t>(RandomPurpose::kLearning)});
}

Individual Evolution::makeIndividual(std::uint32_t generation, std::vector<std::uint32_t> parents,
                                     CppnGenome body_genome, BrainGenotype brain) {
  Body body = developBody(body_genome, config_.robot, config_.cppn);
  const CpgLayout layout = CpgLayout::fromBody(body, config_.cpg);
  std::vector<double> inherited = brain.read(layout);
  Individual born{next_id_++,
                  generation,
                  std::move(parents),
                  std::move(body_genome),
                  std::move(brain),
                  std::move(body),
                  std::move(inherited),
                  MorphologicalTraits{},
                  -1,
                  0.0,
                  false,
                  LearningResult{},
                  std::nullopt,
                  {},
                  false,
                  std::nullopt};
  born.traits = morphologicalTraits(born.body);
  if (born.parents.size() == 2) {
    const Individual& fitter =
        fitterParent(individual(born.parents[0]), individual(born.parents[1]), kSelectionFitness);
    born.tree_distance_to_parent = bodyTreeEditDistance(born.body, fitter.body);
  }
  return born;
}

CppnGenome Evolution::breedBody(const Individual& first, const Individual& second, std::uint64_t generation,
                                std::uint64_t newborn) {
  const EvolutionConfig& e = config_.evolution;
  // NEAT crossover takes the disjoint and excess genes of the fitter parent (by the fitness that
  // selection uses); without crossover the fitter parent's genome is copied.
  const bool first_fitter = &fitterParent(first, second, kSelectionFitness) == &first;
  CppnGenome genome = first.body_genome;
  switch (config_.cppn.crossover) {
    case CppnCrossover::kFirstParent:
      break;
    case CppnCrossover::kNeat: {
      if (!first_fitter) {
        genome = second.body_genome;
      }
      Rng crossover = stream(generation, newborn, RandomPurpose::kCrossover);
      if (crossover.bernoulli(e.crossover_probability)) {
        genome = CppnGenome::crossover(first.body_genome, second.body_genome, first_fitter, crossover);
      }
      break;
    }
  }
  Rng mutation = stream(generation, newborn, RandomPurpose::kBodyMutation);
  if (mutation.bernoulli(e.mutation_probability)) {
    genome.mutate(innovations_, mutation, config_.cppn);
  }
  return genome;
}

std::vector<std::uint32_t> Evolution::survivorsToReevaluate() const {
  if (completed_ == 0 || done() || !newborns_.empty() ||
      config_.evolution.survivors_in_new_environment != SurvivorsInNewEnvironment::kReevaluate) {
    return {};
  }
  const auto generation = static_cast<std::uint32_t>(completed_);
  if (environmentOf(config_, seed_, generation) == environmentOf(config_, seed_, generation - 1)) {
    return {};
  }
  std::vector<std::uint32_t> todo;
  for (std::uint32_t id : population_) {
    if (std::find(reevaluated_.begin(), reevaluated_.end(), id) == reevaluated_.end()) {
      todo.push_back(id);
    }
  }
  return todo;
}

void Evolution::setReevaluated(std::uint32_t id, double fitness) {
  const std::vector<std::uint32_t> todo = survivorsToReevaluate();
  if (std::find(todo.begin(), todo.end(), id) == todo.end()) {
    throw std::invalid_argument("setReevaluated: individual " + std::to_string(id) +
                                " is not a survivor awaiting re-evaluation");
  }
  individuals_.at(id).reevaluated_fitness = fitness;
  reevaluated_.push_back(id);
  reevaluated_fitness_.push_back(fitness);
}

std::vector<std::uint32_t> Evolution::breed() {
  if (!newborns_.empty()) {
    throw std::logic_error("breed: the newborns of the last generation have not all been selected yet");
  }
  if (!survivorsToReevaluate().empty()) {
    throw std::logic_error("breed: survivors of the last generation await their re-evaluation");
  }
  if (done()) {
    throw std::logic_error("breed: the run is complete");
  }
  const auto generation = static_cast<std::uint32_t>(completed_);
  const EvolutionConfig& e = config_.evolution;
  if (generation == 0) {
    for (int i = 0; i < e.population; ++i) {
      Rng body_rng = stream(0, static_cast<std::uint64_t>(i), RandomPurpose::kBodyGenome);
      Rng brain_rng = stream(0, static_cast<std::uint64_t>(i), RandomPurpose::kBrainGenome);
      CppnGenome genome = CppnGenome::random(innovations_, body_rng, config_.cppn);
      BrainGenotype brain = BrainGenotype::random(config_.brain, brain_rng);
      Individual born = makeIndividual(0, {}, std::move(genome), std::move(brain));
      newborns_.push_back(born.id);
      individuals_.emplace(born.id, std::move(born));
    }
    return newborns_;
  }
  std::vector<double> fitness;
  fitness.reserve(population_.size());
  for (std::uint32_t id : population_) {
    fitness.push_back(individual(id).fitness());
  }
  // Fixed bodies: newborn i takes the body of the i-th old individual (in population order)
  // that survivor selection will drop, so every body stays in the population exactly once.
  std::vector<std::size_t> losers;
  if (isFixedBody(mode_)) {
    losers = nonSurvivors(fitness, static_cast<std::size_t>(e.population - e.offspring));
  }
  for (int i = 0; i < e.offspring; ++i) {
    const auto n = static_cast<std::uint64_t>(i);
    Rng selection = stream(generation, n, RandomPurpose::kSelection);
    const auto [a, b] = selectParents(fitness, e.tournament_size, e.distinct_parents, selection);
    const Individual& first = individual(population_[a]);
    const Individual& second = individual(population_[b]);
    CppnGenome genome = isFixedBody(mode_) ? individual(population_[losers[static_cast<std::size_t>(i)]]).body_genome
                                           : breedBody(first, second, generation, n);
    const Individual& brain_parent = fitterParent(first, second, e.brain_parent);
    BrainGenotype brain = brain_parent.brain;
    Rng brain_mutation = stream(generation, n, RandomPurpose::kBrainMutation);
    brain.mutate(config_.brain, brain_mutation);
    Individual born = makeIndividual(generation, {first.id, second.id}, std::move(genome), std::move(brain));
    if (e.inheritance_twin && !born.body.hinges().empty()) {
      // The same stream again: the twin gets the newborn's mutation noise, and no other draw moves.
      BrainGenotype twin = flippedBrain(brain_parent, config_.cpg);
      Rng same_noise = stream(generation, n, RandomPurpose::kBrainMutation);
      twin.mutate(config_.brain, same_noise);
      born.twin = twin.read(CpgLayout::fromBody(born.body, config_.cpg));
      born.twin_lacks_change = brain_parent.written_back > 0.0;
    }
    newborns_.push_back(born.id);
    individuals_.emplace(born.id, std::move(born));
  }
  return newborns_;
}

void Evolution::setLearned(std::uint32_t id, const LearningResult& result) {
  if (std::find(newborns_.begin(), newborns_.end(), id) == newborns_.end()) {
    throw std::invalid_argument("setLearned: individual " + std::to_string(id) + " is not awaiting learning");
  }
  Individual& born = individuals_.at(id);
  if (born.has_result) {
    throw std::invalid_argument("setLearned: individual " + std::to_string(id) + " already has a result");
  }
  if (result.weights.size() != born.inherited.size()) {
    throw std::invalid_argument("setLearned: individual " + std::to_string(id) + " has " +
                                std::to_string(born.inherited.size()) + " CPG weights, the result " +
                                std::to_string(result.weights.size()));
  }
  // Darwinian runs may, as the original code did, keep the learned brains of the initial population.
  const bool darwinian_leak =
      !isLamarckian(mode_) && born.generation == 0 && config_.evolution.darwinian_initial_write_back;
  if (result.learned && (isLamarckian(mode_) || darwinian_leak)) {
    born.written_back = darwinian_leak ? 1.0 : writtenBackFraction(id);
    if (born.written_back > 0.0) {
      born.brain.writeBack(CpgLayout::fromBody(born.body, config_.cpg),
                           blendWeights(born.inherited, result.weights, born.written_back));
    }
  }
  born.result = result;
  born.has_result = true;
}

void Evolution::setTwinFitness(std::uint32_t id, double fitness) {
  if (std::find(newborns_.begin(), newborns_.end(), id) == newborns_.end() || !individual(id).hasTwin()) {
    throw std::invalid_argument("setTwinFitness: individual " + std::to_string(id) +
                                " is not a newborn with an inheritance twin");
  }
  individuals_.at(id).twin_fitness = fitness;
}

GenerationSummary Evolution::select() {
  if (newborns_.empty()) {
    throw std::logic_error("select: nothing was bred");
  }
  for (std::uint32_t id : newborns_) {
    if (!individual(id).has_result) {
      throw std::logic_error("select: individual " + std::to_string(id) + " has not been learned");
    }
    if (individual(id).hasTwin() && !individual(id).twin_fitness) {
      throw std::logic_error("select: the twin of individual " + std::to_string(id) + " has not been evaluated");
    }
  }
  GenerationSummary summary;
  summary.index = static_cast<std::uint32_t>(completed_);
  summary.offspring = newborns_;
  summary.environment = environmentIndex(config_.evolution, seed_, summary.index);
  summary.survivors_reevaluated = !reevaluated_.empty();
  summary.reevaluated = std::move(reevaluated_);
  summary.reevaluated_fitness = std::move(reevaluated_fitness_);
  reevaluated_.clear();
  reevaluated_fitness_.clear();
  if (completed_ == 0) {
    population_ = newborns_;
  } else {
    std::vector<double> old_fitness;
    for (std::uint32_t id : population_) {
      old_fitness.push_back(individual(id).fitness());
    }
    const std::size_t keep = static_cast<std::size_t>(config_.evolution.population - config_.evolution.offspring);
    std::vector<std::uint32_t> next;
    for (std::size_t k : survivorIndices(old_fitness, newborns_.size(), keep)) {
      next.push_back(k < population_.size() ? population_[k] : newborns_[k - population_.size()]);
    }
    population_ = next;
  }
  std::vector<double> fitness;
  for (std::uint32_t id : population_) {
    fitness.push_back(individual(id).fitness());
  }
  summary.population = population_;
  summary.best_fitness = *std::max_element(fitness.begin(), fitness.end());
  summary.mean_fitness = std::accumulate(fitness.begin(), fitness.end(), 0.0) / static_cast<double>(fitness.size());
  std::sort(fitness.begin(), fitness.end());
  const std::size_t mid = fitness.size() / 2;
  summary.median_fitness = fitness.size() % 2 == 1 ? fitness[mid] : 0.5 * (fitness[mid - 1] + fitness[mid]);
  double before = 0.0;
  double delta = 0.0;
  for (std::uint32_t id : newborns_) {
    const LearningResult& r = individual(id).result;
    before += r.fitness_before;
    delta += r.fitness_after - r.fitness_before;
  }
  summary.mean_fitness_before = before / static_cast<double>(newborns_.size());
  summary.mean_learning_delta = delta / static_cast<double>(newborns_.size());
  std::vector<const Body*> bodies;
  std::vector<const MorphologicalTraits*> traits;
  for (std::uint32_t id : population_) {
    bodies.push_back(&individual(id).body);
    traits.push_back(&individual(id).traits);
  }
  summary.diversity = morphologicalDiversity(bodies);
  summary.mean_traits = meanTraits(traits);
  double distance = 0.0;
  for (std::uint32_t id : newborns_) {
    distance += individual(id).tree_distance_to_parent;
  }
  summary.mean_tree_distance_to_parent =
      completed_ == 0 ? std::numeric_limits<double>::quiet_NaN() : distance / static_cast<double>(newborns_.size());
  newborns_.clear();
  ++completed_;
  return summary;
}

}  // namespace lamarck
