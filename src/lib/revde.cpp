#include "lamarck_core/revde.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace lamarck {

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();

double sanitised(double fitness) { return std::isfinite(fitness) ? fitness : kMinusInfinity; }

}  // namespace

std::array<std::array<double, 3>, 3> revdeMatrix(double scaling_factor) {
  const double f = scaling_factor;
  const double f2 = f * f;
  const double f3 = f2 * f;
  // Rows: v1, v2, v3 of eq. de3 written in terms of (w_i, w_j, w_k).
  return {{{1.0, f, -f}, {-f, 1.0 - f2, f + f2}, {f + f2, -f + f2 + f3, 1.0 - 2.0 * f2 - f3}}};
}

void validateRevdeConfig(const RevdeConfig& config) {
  std::ostringstream out;
  if (config.population < 3) {
    out << "RevDE: population is " << config.population << " (needs at least 3 for a triple of distinct members)";
  } else if (config.iterations < 1) {
    out << "RevDE: iterations is " << config.iterations << " (must be at least 1: the initial population)";
  } else if (!std::isfinite(config.initial_sigma) || config.initial_sigma < 0.0) {
    out << "RevDE: initial_sigma is " << config.initial_sigma << " (must be finite and not negative)";
  } else if (!std::isfinite(config.scaling_factor) || config.scaling_factor <= 0.0) {
    out << "RevDE: scaling_factor F is " << config.scaling_factor << " (must be finite and positive)";
  } else if (!(config.crossover_rate >= 0.0 && config.crossover_rate <= 1.0)) {
    out << "RevDE: crossover_rate CR is " << config.crossover_rate << " (must be in [0, 1])";
  } else {
    return;
  }
  throw std::invalid_argument(out.str());
}

double revdeEvaluationBudget(const RevdeConfig& config) {
  validateRevdeConfig(config);
  const double population = config.population;
  return population + (static_cast<double>(config.iterations) - 1.0) * 3.0 * population;
}

RevDE::RevDE(const RevdeConfig& config, std::vector<double> inherited, std::uint64_t seed)
    : config_(config), rng_(seed), inherited_(std::move(inherited)) {
  validateRevdeConfig(config_);
  if (inherited_.empty()) {
    throw std::invalid_argument(
        "RevDE: the weight vector is empty (a body without hinges has nothing to learn; handle it before "
        "learning)");
  }
  for (std::size_t d = 0; d < inherited_.size(); ++d) {
    if (!std::isfinite(inherited_[d])) {
      std::ostringstream out;
      out << "RevDE: inherited weight " << d << " is not finite (" << inherited_[d] << ")";
      throw std::invalid_argument(out.str());
    }
  }
  const auto mu = static_cast<std::size_t>(config_.population);
  candidates_.reserve(mu);
  candidates_.push_back(inherited_);
  for (std::size_t m = 1; m < mu; ++m) {
    std::vector<double> member = inherited_;
    for (double& w : member) {
      w += rng_.normal(0.0, config_.initial_sigma);
    }
    candidates_.push_back(std::move(member));
  }
}

void RevDE::tell(const std::vector<double>& fitness) {
  if (done()) {
    throw std::logic_error("RevDE: tell() after the last iteration");
  }
  if (fitness.size() != candidates_.size()) {
    std::ostringstream out;
    out << "RevDE: " << fitness.size() << " fitness values for a batch of " << candidates_.size() << " candidates";
    throw std::invalid_argument(out.str());
  }
  evaluations_ += static_cast<int>(candidates_.size());
  std::vector<double> batch_fitness(fitness.size());
  std::transform(fitness.begin(), fitness.end(), batch_fitness.begin(), sanitised);
  if (iteration_ == 0) {
    fitness_before_ = batch_fitness.front();
    select(std::move(candidates_), std::move(batch_fitness));
  } else {
    std::vector<std::vector<double>> pool = std::move(population_);
    std::vector<double> pool_fitness = std::move(fitness_);
    for (std::size_t c = 0; c < candidates_.size(); ++c) {
      pool.push_back(std::move(candidates_[c]));
      pool_fitness.push_back(batch_fitness[c]);
    }
    select(std::move(pool), std::move(pool_fitness));
  }
  candidates_.clear();
  ++iteration_;
  history_.push_back(fitness_.front());
  if (!done()) {
    makeOffspring();
  }
}

void RevDE::select(std::vector<std::vector<double>> pool, std::vector<double> pool_fitness) {
  std::vector<std::size_t> order(pool.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Descending fitness; stable, so that of equal fitness the earlier (older) entry comes first.
  // -inf compares equal to -inf, so the order stays a strict weak ordering.
  std::stable_sort(order.begin(), order.end(),
                   [&pool_fitness](std::size_t a, std::size_t b) { return pool_fitness[a] > pool_fitness[b]; });
  const std::size_t keep = std::min(pool.size(), static_cast<std::size_t>(config_.population));
  population_.clear();
  fitness_.clear();
  for (std::size_t r = 0; r < keep; ++r) {
    population_.push_back(std::move(pool[order[r]]));
    fitness_.push_back(pool_fitness[order[r]]);
  }
}

void RevDE::makeOffspring() {
  const auto mu = population_.size();
  const std::size_t dim = inherited_.size();
  const auto r = revdeMatrix(config_.scaling_factor);
  // The triples: member t with the t-th entries of two independent random permutations (the
  // original code; a triple may repeat a member), or consecutive members of one permutation.
  const bool independent = config_.triples == RevdeTriples::kPermutations;
  const std::vector<int> perm = rng_.permutation(static_cast<int>(mu));
  const std::vector<int> perm_k = independent ? rng_.permutation(static_cast<int>(mu)) : std::vector<int>{};
  candidates_.clear();
  candidates_.reserve(3 * mu);
  for (std::size_t t = 0; t < mu; ++t) {
    const std::array<std::size_t, 3> members =
        independent
            ? std::array<std::size_t, 3>{t, static_cast<std::size_t>(perm[t]), static_cast<std::size_t>(perm_k[t])}
            : std::array<std::size_t, 3>{static_cast<std::size_t>(perm[t]),
                                         static_cast<std::size_t>(perm[(t + 1) % mu]),
                                         static_cast<std::size_t>(perm[(t + 2) % mu])};
    const std::vector<double>& wi = population_[members[0]];
    const std::vector<double>& wj = population_[members[1]];
    const std::vector<double>& wk = population_[members[2]];
    for (std::size_t row = 0; row < 3; ++row) {
      const std::vector<double>& parent = population_[members[row]];
      // Mutant v_row = R[row] (w_i, w_j, w_k) (eq. de3), crossed with its parent (eq. de2); with
      // force_one_dimension, one random dimension always comes from the mutant (classic DE).
      const std::size_t forced = config_.force_one_dimension ? static_cast<std::size_t>(rng_.below(dim)) : dim;
      std::vector<double> child(dim);
      for (std::size_t d = 0; d < dim; ++d) {
        const bool from_mutant = d == forced || rng_.bernoulli(config_.crossover_rate);
        child[d] = from_mutant ? r[row][0] * wi[d] + r[row][1] * wj[d] + r[row][2] * wk[d] : parent[d];
      }
      candidates_.push_back(std::move(child));
    }
  }
}

RevdeResult RevDE::result() const {
  if (iteration_ == 0) {
    throw std::logic_error("RevDE: no result before the initial population has been evaluated");
  }
  RevdeResult result;
  result.best_weights = population_.front();
  result.best_fitness = fitness_.front();
  result.fitness_before = fitness_before_;
  result.evaluations = evaluations_;
  result.best_fitness_history = history_;
  return result;
}

RevdeResult RevDE::run(const RevdeConfig& config, const std::vector<double>& inherited, const BatchEvaluator& evaluate,
                       std::uint64_t seed) {
  RevDE revde(config, inherited, seed);
  while (!revde.done()) {
    revde.tell(evaluate(revde.candidates()));
  }
  return revde.result();
}

}  // namespace lamarck
