// Tests of RevDE (revde.hpp): budget, the reversible map of eq. de3, crossover, selection,
// seeding, robustness, and that it beats random search on two benchmark functions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <vector>

#include "lamarck_core/config.hpp"
#include "lamarck_core/random.hpp"
#include "lamarck_core/revde.hpp"

using lamarck::BatchEvaluator;
using lamarck::RevDE;
using lamarck::RevdeConfig;
using lamarck::RevdeResult;
using lamarck::Rng;

namespace {

using Vector = std::vector<double>;
using Batch = std::vector<Vector>;

double sphere(const Vector& x) {
  double s = 0.0;
  for (double v : x) {
    s += v * v;
  }
  return s;
}

double rastrigin(const Vector& x) {
  double s = 10.0 * static_cast<double>(x.size());
  for (double v : x) {
    s += v * v - 10.0 * std::cos(2.0 * M_PI * v);
  }
  return s;
}

/// Minimising f by maximising -f.
BatchEvaluator negated(double (*f)(const Vector&)) {
  return [f](const Batch& batch) {
    Vector out;
    out.reserve(batch.size());
    for (const Vector& x : batch) {
      out.push_back(-f(x));
    }
    return out;
  };
}

bool bitIdentical(const Vector& a, const Vector& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

Vector randomVector(Rng& rng, std::size_t n, double lo, double hi) {
  Vector v(n);
  for (double& x : v) {
    x = rng.uniform(lo, hi);
  }
  return v;
}

}  // namespace

TEST(RevDE, DefaultsCost280EvaluationsInBatchesOf10Then30) {
  const RevdeConfig config;
  std::vector<std::size_t> batches;
  int calls = 0;
  const BatchEvaluator count = [&](const Batch& batch) {
    ++calls;
    batches.push_back(batch.size());
    return negated(sphere)(batch);
  };
  const RevdeResult r = RevDE::run(config, Vector(7, 1.0), count, 1);
  std::size_t total = 0;
  for (std::size_t b : batches) {
    total += b;
  }
  EXPECT_EQ(total, 280U);
  EXPECT_EQ(r.evaluations, 280);
  EXPECT_EQ(lamarck::revdeEvaluationBudget(config), 280);
  EXPECT_EQ(calls, config.iterations);
  ASSERT_EQ(batches.size(), 10U);
  EXPECT_EQ(batches.front(), 10U);
  for (std::size_t i = 1; i < batches.size(); ++i) {
    EXPECT_EQ(batches[i], 30U);
  }
  EXPECT_EQ(r.best_fitness_history.size(), 10U);

  RevdeConfig small;
  small.population = 5;
  small.iterations = 3;
  EXPECT_EQ(RevDE::run(small, Vector(3, 1.0), negated(sphere), 2).evaluations, 5 + 2 * 15);
  small.iterations = 1;
  EXPECT_EQ(RevDE::run(small, Vector(3, 1.0), negated(sphere), 2).evaluations, 5);
}

TEST(RevDE, MatrixEqualsTheSequentialFormOfEqDe3) {
  Rng rng(7);
  for (double f : {0.5, 0.1, 0.9, 1.0, 2.0}) {
    const auto r = lamarck::revdeMatrix(f);
    // det R = 1: R is a product of three unit shears, hence reversible.
    const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                       r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                       r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
    EXPECT_NEAR(det, 1.0, 1e-12) << "F = " << f;
    for (int trial = 0; trial < 200; ++trial) {
      const double wi = rng.normal(0.0, 3.0);
      const double wj = rng.normal(0.0, 3.0);
      const double wk = rng.normal(0.0, 3.0);
      // eq. de3
      const double v1 = wi + f * (wj - wk);
      const double v2 = wj + f * (wk - v1);
      const double v3 = wk + f * (v1 - v2);
      const double scale = 1e-12 * (1.0 + std::abs(wi) + std::abs(wj) + std::abs(wk)) * (1.0 + f * f * f);
      EXPECT_NEAR(r[0][0] * wi + r[0][1] * wj + r[0][2] * wk, v1, scale);
      EXPECT_NEAR(r[1][0] * wi + r[1][1] * wj + r[1][2] * wk, v2, scale);
      EXPECT_NEAR(r[2][0] * wi + r[2][1] * wj + r[2][2] * wk, v3, scale);
      // Reversibility: undoing the three shears in reverse order gives (w_i, w_j, w_k) back.
      const double bk = v3 - f * (v1 - v2);
      const double bj = v2 - f * (bk - v1);
      const double bi = v1 - f * (bj - bk);
      EXPECT_NEAR(bi, wi, scale);
      EXPECT_NEAR(bj, wj, scale);
      EXPECT_NEAR(bk, wk, scale);
    }
  }
}

// With CR = 1 every candidate is a pure mutant: each consecutive three are R (w_i, w_j, w_k) of
// a triple of the population, and the triples are (p[t], p[t+1], p[t+2]) of one permutation.
TEST(RevDE, CandidatesAreTheReversibleMapOfCyclicPermutationTriples) {
  RevdeConfig config;
  config.crossover_rate = 1.0;
  config.triples = lamarck::RevdeTriples::kDistinct;
  RevDE revde(config, Vector{0.3, -1.0, 2.0, 0.5}, 99);
  revde.tell(negated(sphere)(revde.candidates()));
  const Batch& pop = revde.population();
  const Batch& cand = revde.candidates();
  const auto mu = pop.size();
  ASSERT_EQ(cand.size(), 3 * mu);
  const auto r = lamarck::revdeMatrix(config.scaling_factor);
  auto matches = [&](const Vector& c, std::size_t row, std::size_t i, std::size_t j, std::size_t k) {
    for (std::size_t d = 0; d < c.size(); ++d) {
      const double v = r[row][0] * pop[i][d] + r[row][1] * pop[j][d] + r[row][2] * pop[k][d];
      if (std::abs(v - c[d]) > 1e-12 * (1.0 + std::abs(v))) {
        return false;
      }
    }
    return true;
  };
  std::vector<std::array<std::size_t, 3>> triples;
  for (std::size_t t = 0; t < mu; ++t) {
    int found = 0;
    std::array<std::size_t, 3> triple{};
    for (std::size_t i = 0; i < mu; ++i) {
      for (std::size_t j = 0; j < mu; ++j) {
        for (std::size_t k = 0; k < mu; ++k) {
          if (matches(cand[3 * t], 0, i, j, k) && matches(cand[3 * t + 1], 1, i, j, k) &&
              matches(cand[3 * t + 2], 2, i, j, k)) {
            ++found;
            triple = {i, j, k};
          }
        }
      }
    }
    ASSERT_EQ(found, 1) << "triple " << t;
    EXPECT_NE(triple[0], triple[1]);
    EXPECT_NE(triple[1], triple[2]);
    EXPECT_NE(triple[0], triple[2]);
    triples.push_back(triple);
  }
  std::vector<int> first_uses(mu, 0);
  for (std::size_t t = 0; t < mu; ++t) {
    const auto& next = triples[(t + 1) % mu];
    EXPECT_EQ(triples[t][1], next[0]);
    EXPECT_EQ(triples[t][2], next[1]);
    ++first_uses[triples[t][0]];
  }
  for (int uses : first_uses) {
    EXPECT_EQ(uses, 1);  // every member heads exactly one triple
  }
}

// With CR = 0 crossover keeps the parent everywhere but in the one forced dimension, which comes
// from the mutant; with CR = 0.9 about 0.9 + 0.1 / D of the dimensions come from the mutant.
TEST(RevDE, BinomialCrossoverTakesAtLeastOneDimensionFromTheMutant) {
  for (double cr : {0.0, 0.9}) {
    RevdeConfig config;
    config.crossover_rate = cr;
    config.force_one_dimension = true;
    config.triples =
        lamarck::RevdeTriples::kDistinct;  // a triple that repeats a member can give a mutant equal to its parent
    const std::size_t dim = 50;
    Rng start_rng(5);
    RevDE revde(config, randomVector(start_rng, dim, -1.0, 1.0), 1234);
    revde.tell(negated(sphere)(revde.candidates()));
    const Batch& pop = revde.population();
    int from_parent_total = 0;
    int dims_total = 0;
    for (const Vector& c : revde.candidates()) {
      // Its parent is the population member it agrees with in the most dimensions.
      int best = -1;
      for (const Vector& p : pop) {
        int same = 0;
        for (std::size_t d = 0; d < dim; ++d) {
          same += c[d] == p[d] ? 1 : 0;
        }
        best = std::max(best, same);
      }
      if (cr == 0.0) {
        EXPECT_EQ(best, static_cast<int>(dim) - 1);
      }
      from_parent_total += best;
      dims_total += static_cast<int>(dim);
    }
    if (cr > 0.0) {
      const double from_mutant = 1.0 - static_cast<double>(from_parent_total) / dims_total;
      EXPECT_NEAR(from_mutant, 0.9 + 0.1 / dim, 0.03);  // 1500 dimensions: sd 0.008
    }
  }
}

// The original code's triples: member t, then the t-th entries of two independent permutations.
// With CR = 1 each candidate three is R (w_t, w_p[t], w_q[t]); p and q are permutations, and
// over many seeds some triple repeats a member.
TEST(RevDE, PermutationTriplesHeadEveryMemberInTurn) {
  RevdeConfig config;
  config.crossover_rate = 1.0;
  ASSERT_EQ(config.triples, lamarck::RevdeTriples::kPermutations);
  const auto r = lamarck::revdeMatrix(config.scaling_factor);
  int repeats = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    RevDE revde(config, Vector{0.3, -1.0, 2.0, 0.5, 1.5}, seed);
    revde.tell(negated(sphere)(revde.candidates()));
    const Batch& pop = revde.population();
    const Batch& cand = revde.candidates();
    const auto mu = pop.size();
    ASSERT_EQ(cand.size(), 3 * mu);
    auto matches = [&](const Vector& c, std::size_t row, std::size_t i, std::size_t j, std::size_t k) {
      for (std::size_t d = 0; d < c.size(); ++d) {
        const double v = r[row][0] * pop[i][d] + r[row][1] * pop[j][d] + r[row][2] * pop[k][d];
        if (std::abs(v - c[d]) > 1e-12 * (1.0 + std::abs(v))) {
          return false;
        }
      }
      return true;
    };
    std::vector<int> uses_j(mu, 0);
    std::vector<int> uses_k(mu, 0);
    for (std::size_t t = 0; t < mu; ++t) {
      bool found = false;
      for (std::size_t j = 0; j < mu && !found; ++j) {
        for (std::size_t k = 0; k < mu && !found; ++k) {
          if (matches(cand[3 * t], 0, t, j, k) && matches(cand[3 * t + 1], 1, t, j, k) &&
              matches(cand[3 * t + 2], 2, t, j, k)) {
            found = true;
            ++uses_j[j];
            ++uses_k[k];
            repeats += (j == t || k == t || j == k) ? 1 : 0;
          }
        }
      }
      ASSERT_TRUE(found) << "seed " << seed << ", triple " << t << " is not headed by member " << t;
    }
    for (std::size_t m = 0; m < mu; ++m) {
      EXPECT_EQ(uses_j[m], 1) << "seed " << seed;
      EXPECT_EQ(uses_k[m], 1) << "seed " << seed;
    }
  }
  EXPECT_GT(repeats, 0);
}

// Without the forced dimension (the paper's eq. de2), CR = 0 gives copies of the parents.
TEST(RevDE, CrossoverWithoutForcedDimensionCanCopyTheParent) {
  RevdeConfig config;
  config.crossover_rate = 0.0;
  ASSERT_FALSE(config.force_one_dimension);
  Rng start_rng(5);
  RevDE revde(config, randomVector(start_rng, 8, -1.0, 1.0), 77);
  revde.tell(negated(sphere)(revde.candidates()));
  for (const Vector& c : revde.candidates()) {
    const bool is_member =
        std::any_of(revde.population().begin(), revde.population().end(), [&c](const Vector& p) { return p == c; });
    EXPECT_TRUE(is_member);
  }
}

TEST(RevDE, InitialPopulationIsTheInheritedVectorAndNoisyCopies) {
  const RevdeConfig config;
  Rng rng(8);
  const Vector inherited = randomVector(rng, 1000, -2.0, 2.0);
  RevDE revde(config, inherited, 31);
  const Batch& initial = revde.candidates();
  ASSERT_EQ(initial.size(), 10U);
  EXPECT_TRUE(bitIdentical(initial.front(), inherited));
  double sum = 0.0;
  double sum2 = 0.0;
  for (std::size_t m = 1; m < initial.size(); ++m) {
    for (std::size_t d = 0; d < inherited.size(); ++d) {
      const double noise = initial[m][d] - inherited[d];
      sum += noise;
      sum2 += noise * noise;
    }
  }
  const double n = 9000.0;
  EXPECT_NEAR(sum / n, 0.0, 0.025);
  EXPECT_NEAR(std::sqrt(sum2 / n), config.initial_sigma, 0.02);
}

TEST(RevDE, ReportsFitnessBeforeLearningAndAMonotoneHistory) {
  const RevdeConfig config;
  const Vector inherited{1.0, -2.0, 0.5, 3.0, -1.5};
  Vector first_seen;
  const BatchEvaluator evaluate = [&](const Batch& batch) {
    if (first_seen.empty()) {
      first_seen = batch.front();
    }
    return negated(rastrigin)(batch);
  };
  const RevdeResult r = RevDE::run(config, inherited, evaluate, 17);
  EXPECT_TRUE(bitIdentical(first_seen, inherited));
  EXPECT_EQ(r.fitness_before, -rastrigin(inherited));
  EXPECT_EQ(r.best_fitness, -rastrigin(r.best_weights));
  EXPECT_EQ(r.best_fitness, r.best_fitness_history.back());
  EXPECT_GE(r.best_fitness, r.fitness_before);
  for (std::size_t i = 1; i < r.best_fitness_history.size(); ++i) {
    EXPECT_GE(r.best_fitness_history[i], r.best_fitness_history[i - 1]);
  }
}

TEST(RevDE, TiesKeepTheOlderMembers) {
  // Every vector has the same fitness: the initial population survives unchanged, in order.
  const RevdeConfig config;
  const Vector inherited{0.1, 0.2, 0.3};
  RevDE revde(config, inherited, 5);
  const Batch initial = revde.candidates();
  while (!revde.done()) {
    revde.tell(Vector(revde.candidates().size(), 1.0));
  }
  ASSERT_EQ(revde.population().size(), initial.size());
  for (std::size_t m = 0; m < initial.size(); ++m) {
    EXPECT_TRUE(bitIdentical(revde.population()[m], initial[m]));
  }
  EXPECT_TRUE(bitIdentical(revde.result().best_weights, inherited));
}

TEST(RevDE, NonFiniteFitnessCountsAsMinusInfinity) {
  const RevdeConfig config;
  const Vector inherited{0.5, 0.5};
  // Only the inherited vector gets a finite fitness; everything else is NaN or +-inf.
  int call = 0;
  const BatchEvaluator evaluate = [&](const Batch& batch) {
    Vector out(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const int kind = static_cast<int>((i + static_cast<std::size_t>(call)) % 3);
      out[i] = kind == 0
                   ? std::numeric_limits<double>::quiet_NaN()
                   : (kind == 1 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity());
    }
    if (call == 0) {
      out[0] = -5.0;
    }
    ++call;
    return out;
  };
  const RevdeResult r = RevDE::run(config, inherited, evaluate, 3);
  EXPECT_TRUE(bitIdentical(r.best_weights, inherited));
  EXPECT_EQ(r.best_fitness, -5.0);
  EXPECT_EQ(r.fitness_before, -5.0);
  EXPECT_EQ(r.evaluations, 280);
  // A NaN for the inherited vector is reported as -inf.
  const RevdeResult all_nan = RevDE::run(
      config, inherited, [](const Batch& b) { return Vector(b.size(), std::nan("")); }, 3);
  EXPECT_EQ(all_nan.fitness_before, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(all_nan.best_fitness, -std::numeric_limits<double>::infinity());
}

TEST(RevDE, RejectsBadInputs) {
  const RevdeConfig config;
  try {
    RevDE(config, Vector{}, 1);
    FAIL() << "an empty vector was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("without hinges"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RevDE::run(config, Vector{}, negated(sphere), 1), std::invalid_argument);
  EXPECT_THROW(RevDE(config, Vector{1.0, std::nan("")}, 1), std::invalid_argument);
  for (auto bad : {&RevdeConfig::scaling_factor, &RevdeConfig::crossover_rate, &RevdeConfig::initial_sigma}) {
    RevdeConfig c = config;
    c.*bad = -1.0;
    EXPECT_THROW(RevDE(c, Vector{1.0}, 1), std::invalid_argument);
  }
  RevdeConfig c = config;
  c.population = 2;
  EXPECT_THROW(RevDE(c, Vector{1.0}, 1), std::invalid_argument);
  c = config;
  c.iterations = 0;
  EXPECT_THROW(RevDE(c, Vector{1.0}, 1), std::invalid_argument);
  c = config;
  c.crossover_rate = 1.5;
  EXPECT_THROW(RevDE(c, Vector{1.0}, 1), std::invalid_argument);

  // Wrong batch answers, tell() after the end, result() before the start.
  EXPECT_THROW(RevDE::run(
                   config, Vector{1.0}, [](const Batch& b) { return Vector(b.size() - 1, 0.0); }, 1),
               std::invalid_argument);
  RevDE revde(config, Vector{1.0, 2.0}, 1);
  EXPECT_THROW(revde.result(), std::logic_error);
  EXPECT_THROW(revde.tell(Vector(3, 0.0)), std::invalid_argument);
  while (!revde.done()) {
    revde.tell(negated(sphere)(revde.candidates()));
  }
  EXPECT_TRUE(revde.candidates().empty());
  EXPECT_THROW(revde.tell(Vector{}), std::logic_error);
  EXPECT_EQ(revde.iteration(), config.iterations);
}

TEST(RevDE, SameSeedSameResultBitForBit) {
  const RevdeConfig config;
  Rng rng(21);
  const Vector start = randomVector(rng, 20, -5.12, 5.12);
  const RevdeResult a = RevDE::run(config, start, negated(rastrigin), 1000);
  const RevdeResult b = RevDE::run(config, start, negated(rastrigin), 1000);
  const RevdeResult c = RevDE::run(config, start, negated(rastrigin), 1001);
  EXPECT_TRUE(bitIdentical(a.best_weights, b.best_weights));
  EXPECT_TRUE(bitIdentical(a.best_fitness_history, b.best_fitness_history));
  EXPECT_EQ(a.best_fitness, b.best_fitness);
  EXPECT_FALSE(bitIdentical(a.best_weights, c.best_weights));
  // Step-wise use with an evaluator that answers in any way gives the same as run().
  RevDE stepwise(config, start, 1000);
  while (!stepwise.done()) {
    stepwise.tell(negated(rastrigin)(stepwise.candidates()));
  }
  EXPECT_TRUE(bitIdentical(stepwise.result().best_weights, a.best_weights));
}

// RevDE against random search with the same budget (280 evaluations), dimension 20, over 30
// seeds. Both start from the same point, drawn uniformly in the functions' usual domain
// [-5.12, 5.12]^20. The random search is the fair ablation of RevDE's operator: it evaluates the
// start and 279 samples start + N(0, initial_sigma^2 I), i.e. it continues RevDE's own initial
// population for the whole budget, keeping the best. RevDE must be better on average and on a
// majority of the seeds (paired by seed).
//
// (Uniform sampling of the whole domain is not a fair baseline for a learner that refines an
// inherited vector: on the sphere it finds better points than any local method from a far start.)
namespace {

struct Comparison {
  double revde_mean = 0.0;
  double random_mean = 0.0;
  int revde_wins = 0;
};

Comparison compare(double (*f)(const Vector&)) {
  const RevdeConfig config;
  const auto budget = static_cast<int>(lamarck::revdeEvaluationBudget(config));
  const int seeds = 30;
  Comparison out;
  for (int seed = 0; seed < seeds; ++seed) {
    const auto s = static_cast<std::uint64_t>(seed);
    Rng start_rng(lamarck::deriveSeed(s, {1}));
    const Vector start = randomVector(start_rng, 20, -5.12, 5.12);
    const RevdeResult r = RevDE::run(config, start, negated(f), lamarck::deriveSeed(s, {2}));
    EXPECT_EQ(r.evaluations, budget);
    const double revde_best = -r.best_fitness;

    Rng search_rng(lamarck::deriveSeed(s, {3}));
    double random_best = f(start);
    for (int e = 1; e < budget; ++e) {
      Vector x = start;
      for (double& v : x) {
        v += search_rng.normal(0.0, config.initial_sigma);
      }
      random_best = std::min(random_best, f(x));
    }
    out.revde_mean += revde_best / seeds;
    out.random_mean += random_best / seeds;
    out.revde_wins += revde_best < random_best ? 1 : 0;
  }
  return out;
}

}  // namespace

TEST(RevDE, BeatsRandomSearchOnTheSphere) {
  const Comparison c = compare(sphere);
  std::cout << "sphere (minimised), mean best of 30 seeds: RevDE " << c.revde_mean << ", random search "
            << c.random_mean << "; RevDE better on " << c.revde_wins << " of 30 seeds\n";
  EXPECT_LT(c.revde_mean, c.random_mean);
  EXPECT_GE(c.revde_wins, 16);
}

TEST(RevDE, BeatsRandomSearchOnRastrigin) {
  const Comparison c = compare(rastrigin);
  std::cout << "Rastrigin (minimised), mean best of 30 seeds: RevDE " << c.revde_mean << ", random search "
            << c.random_mean << "; RevDE better on " << c.revde_wins << " of 30 seeds\n";
  EXPECT_LT(c.revde_mean, c.random_mean);
  EXPECT_GE(c.revde_wins, 24);
}
