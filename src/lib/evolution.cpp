#include "lamarck_core/evolution.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "lamarck_core/cpg.hpp"
#include "lamarck_core/develop.hpp"

namespace lamarck {

EvolutionMode parseEvolutionMode(const std::string& name) {
  if (name == "lamarckian") {
    return EvolutionMode::kLamarckian;
  }
  if (name == "darwinian") {
    return EvolutionMode::kDarwinian;
  }
  if (name == "fixed_body") {
    return EvolutionMode::kFixedBody;
  }
  throw std::invalid_argument("unknown evolution mode '" + name + "' (lamarckian, darwinian or fixed_body)");
}

std::string evolutionModeName(EvolutionMode mode) {
  switch (mode) {
    case EvolutionMode::kLamarckian:
      return "lamarckian";
    case EvolutionMode::kDarwinian:
      return "darwinian";
    case EvolutionMode::kFixedBody:
      return "fixed_body";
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
  std::stable_sort(order.begin(), order.end(),
                   [&old_fitness](std::size_t a, std::size_t b) { return old_fitness[a] > old_fitness[b]; });
  order.resize(std::min(keep, order.size()));
  for (std::size_t j = 0; j < offspring; ++j) {
    order.push_back(old_fitness.size() + j);
  }
  return order;
}

const Individual& brainParent(const Individual& first, const Individual& second) {
  return second.fitness() > first.fitness() ? second : first;
}

Evolution::Evolution(const Config& config, EvolutionMode mode, std::uint64_t seed)
    : config_(config), mode_(mode), seed_(seed) {}

Rng Evolution::stream(std::uint64_t generation, std::uint64_t newborn, RandomPurpose purpose) const {
  return Rng(deriveSeed(seed_, {generation, newborn, static_cast<std::uint64_t>(purpose)}));
}

std::uint64_t Evolution::learningSeed(std::uint32_t id) const {
  return deriveSeed(seed_, {id, static_cast<std::uint64_t>(RandomPurpose::kLearning)});
}

Individual Evolution::makeIndividual(std::uint32_t generation, std::vector<std::uint32_t> parents,
                                     CppnGenome body_genome, BrainGenotype brain) {
  Body body = developBody(body_genome, config_.robot);
  const CpgLayout layout = CpgLayout::fromBody(body, config_.cpg.neighbour_distance);
  std::vector<double> inherited = brain.read(layout);
  return Individual{next_id_++,       generation,      std::move(parents),   std::move(body_genome),
                    std::move(brain), std::move(body), std::move(inherited), false,
                    LearningResult{}};
}

std::vector<std::uint32_t> Evolution::breed() {
  if (!newborns_.empty()) {
    throw std::logic_error("breed: the newborns of the last generation have not all been selected yet");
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
  for (int i = 0; i < e.offspring; ++i) {
    const auto n = static_cast<std::uint64_t>(i);
    Rng selection = stream(generation, n, RandomPurpose::kSelection);
    const Individual& first = individual(population_[tournament(fitness, e.tournament_size, selection)]);
    const Individual& second = individual(population_[tournament(fitness, e.tournament_size, selection)]);
    const Individual& better = brainParent(first, second);
    CppnGenome genome = better.body_genome;
    if (mode_ != EvolutionMode::kFixedBody) {
      Rng crossover = stream(generation, n, RandomPurpose::kCrossover);
      if (crossover.bernoulli(e.crossover_probability)) {
        genome = CppnGenome::crossover(first.body_genome, second.body_genome, &better == &first, crossover);
      }
      Rng mutation = stream(generation, n, RandomPurpose::kBodyMutation);
      if (mutation.bernoulli(e.mutation_probability)) {
        genome.mutate(innovations_, mutation, config_.cppn);
      }
    }
    BrainGenotype brain = better.brain;
    Rng brain_mutation = stream(generation, n, RandomPurpose::kBrainMutation);
    brain.mutate(config_.brain, brain_mutation);
    Individual born = makeIndividual(generation, {first.id, second.id}, std::move(genome), std::move(brain));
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
  const bool write_back = mode_ == EvolutionMode::kLamarckian ||
                          (mode_ == EvolutionMode::kFixedBody && config_.evolution.fixed_body_lamarckian);
  if (write_back && result.learned) {
    born.brain.writeBack(CpgLayout::fromBody(born.body, config_.cpg.neighbour_distance), result.weights);
  }
  born.result = result;
  born.has_result = true;
}

GenerationSummary Evolution::select() {
  if (newborns_.empty()) {
    throw std::logic_error("select: nothing was bred");
  }
  for (std::uint32_t id : newborns_) {
    if (!individual(id).has_result) {
      throw std::logic_error("select: individual " + std::to_string(id) + " has not been learned");
    }
  }
  GenerationSummary summary;
  summary.index = static_cast<std::uint32_t>(completed_);
  summary.offspring = newborns_;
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
  newborns_.clear();
  ++completed_;
  return summary;
}

}  // namespace lamarck
