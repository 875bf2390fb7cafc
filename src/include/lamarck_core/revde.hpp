// RevDE, reversible differential evolution (Tomczak et al. 2020), the learner of the paper's
// "Learning loop": it tunes one body's CPG weight vector, starting from the inherited one.
// Fitness is MAXIMISED.
//
// One run, with mu = RevdeConfig::population, F = scaling_factor, CR = crossover_rate:
//   Iteration 1: the population is the inherited vector followed by mu - 1 copies of it with
//     N(0, initial_sigma) noise added to every entry; all mu are evaluated. The inherited vector's
//     fitness is the "fitness before learning".
//   Iterations 2..T (T = iterations), each:
//     1. Triples, by RevdeConfig::triples. "permutations" (the original code): two independent
//        random permutations p, q of 0..mu-1 are drawn and triple t is (t, p[t], q[t]), so
//        every member heads one triple and a triple may repeat a member. "distinct": one random
//        permutation p, triple t is (p[t], p[(t+1) % mu], p[(t+2) % mu]); every member appears
//        in exactly three triples, once in each position, and mu >= 3 keeps them distinct.
//     2. Reversible differential mutation (eq. de3 of the paper), applied to (w_i, w_j, w_k):
//          v1 = w_i + F (w_j - w_k),  v2 = w_j + F (w_k - v1),  v3 = w_k + F (v1 - v2),
//        i.e. the linear map (v1, v2, v3) = R (w_i, w_j, w_k) with
//          R = [[1, F, -F], [-F, 1-F^2, F+F^2], [F+F^2, -F+F^2+F^3, 1-2F^2-F^3]],
//        a product of three shears, so det R = 1 and the map is invertible. It is applied in the
//        matrix form R (revdeMatrix); the tests check it against the sequential form.
//     3. Binomial crossover (eq. de2; the paper's formula has w_n on both sides, the intended
//        operator is classical DE's): candidate v_t of a triple takes its parent p_t = the t-th
//        member of the triple (v1 <- w_i, v2 <- w_j, v3 <- w_k); each dimension comes from v_t
//        with probability CR and from p_t otherwise. With force_one_dimension, one dimension d*
//        drawn uniformly always comes from v_t (classic DE, Storn and Price); the paper's eq. de2
//        and the original code have no forced dimension.
//     4. The 3 mu candidates are evaluated in one batch, and the best mu of the mu + 3 mu
//        (old population first, then the candidates in generation order) survive. The sort is
//        stable: of equal fitness the older, then the earlier, one wins.
//   Evaluations: mu + (T - 1) * 3 mu; the defaults (10, 10) give 10 + 9 * 30 = 280.
//
// Fitness values that are not finite (NaN, +-inf: e.g. an unstable simulation) count as -inf:
// such a vector is never selected over one with a finite fitness, and is reported as -inf.
// Every random draw comes from one Rng seeded by the constructor's seed, in a fixed order
// (initial noise member by member, then per iteration: the permutation or two, and for every
// candidate d* when it is forced, and the crossover mask). The same seed and the same fitness values give the same
// result bit for bit, whatever the evaluator's parallelism.
//
// A zero-dimensional vector (a body without hinges) is rejected with std::invalid_argument:
// such a body has nothing to learn, and the caller is expected to handle it before learning.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "lamarck_core/config.hpp"
#include "lamarck_core/random.hpp"

namespace lamarck {

/// Evaluates a batch of weight vectors at once; returns one fitness per vector, in order.
using BatchEvaluator = std::function<std::vector<double>(const std::vector<std::vector<double>>&)>;

/// The reversible map R of eq. de3 for scaling factor F, row-major: v_r = sum_c R[r][c] w_c.
std::array<std::array<double, 3>, 3> revdeMatrix(double scaling_factor);

/// Checks a RevDE config (population >= 3, iterations >= 1, finite initial_sigma >= 0,
/// finite F > 0, CR in [0, 1]); throws std::invalid_argument naming the bad value.
void validateRevdeConfig(const RevdeConfig& config);

/// Number of evaluations one run costs: population + (iterations - 1) * 3 * population, in
/// doubles: absurd settings give a large number (for a server to refuse), not an overflow.
/// Throws as validateRevdeConfig does.
double revdeEvaluationBudget(const RevdeConfig& config);

struct RevdeResult {
  std::vector<double> best_weights;  ///< best vector seen (the top of the final population)
  double best_fitness = 0.0;
  double fitness_before = 0.0;  ///< fitness of the unchanged inherited vector
  int evaluations = 0;          ///< vectors evaluated in total
  /// Best fitness in the population after each completed iteration (entry 0: the initial one).
  std::vector<double> best_fitness_history;
};

/// A RevDE run, step by step (ask / tell), so that a caller can send each batch wherever it
/// likes. Usage:
///   RevDE revde(config, inherited, seed);
///   while (!revde.done()) revde.tell(evaluate(revde.candidates()));
///   RevdeResult r = revde.result();
class RevDE {
 public:
  /// Draws the initial population. Throws std::invalid_argument for a bad config, an empty
  /// inherited vector or one with a non-finite value.
  RevDE(const RevdeConfig& config, std::vector<double> inherited, std::uint64_t seed);

  /// True when all iterations are done (candidates() is then empty).
  bool done() const { return iteration_ >= config_.iterations; }

  /// The batch waiting for its fitness: the initial population, then each iteration's 3 mu.
  const std::vector<std::vector<double>>& candidates() const { return candidates_; }

  /// Reports the fitness of candidates(), in order, and advances to the next batch.
  /// Throws std::invalid_argument when the count differs from candidates().size() and
  /// std::logic_error when the run is done.
  void tell(const std::vector<double>& fitness);

  /// Completed iterations (0 until the initial population's fitness is told).
  int iteration() const { return iteration_; }
  int evaluations() const { return evaluations_; }
  int dimension() const { return static_cast<int>(inherited_.size()); }

  /// The current population, best first, and its fitness (empty before the first tell).
  const std::vector<std::vector<double>>& population() const { return population_; }
  const std::vector<double>& populationFitness() const { return fitness_; }

  /// The result so far; throws std::logic_error before the first tell.
  RevdeResult result() const;

  /// A whole run: ask, evaluate, tell until done. The evaluator must return one value per vector
  /// (std::invalid_argument otherwise).
  static RevdeResult run(const RevdeConfig& config, const std::vector<double>& inherited,
                         const BatchEvaluator& evaluate, std::uint64_t seed);

 private:
  void makeOffspring();
  void select(std::vector<std::vector<double>> pool, std::vector<double> pool_fitness);

  RevdeConfig config_;
  Rng rng_;
  std::vector<double> inherited_;
  std::vector<std::vector<double>> candidates_;
  std::vector<std::vector<double>> population_;
  std::vector<double> fitness_;
  std::vector<double> history_;
  double fitness_before_ = 0.0;
  int iteration_ = 0;
  int evaluations_ = 0;
};

}  // namespace lamarck
