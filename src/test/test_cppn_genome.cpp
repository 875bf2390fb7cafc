#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "lamarck_core/cppn_genome.hpp"

using lamarck::CppnActivation;
using lamarck::CppnConfig;
using lamarck::CppnGenome;
using lamarck::CppnGenomeRecord;
using lamarck::CppnLinkGene;
using lamarck::CppnMutation;
using lamarck::CppnNodeGene;
using lamarck::CppnNodeKind;
using lamarck::InnovationDatabase;
using lamarck::Rng;
namespace cppn = lamarck::cppn;

namespace {

constexpr std::uint8_t kInputKind = 0;
constexpr std::uint8_t kBiasKind = 1;
constexpr std::uint8_t kOutputKind = 2;
constexpr std::uint8_t kHiddenKind = 3;
constexpr std::uint8_t kTanh = 0;
constexpr std::uint8_t kLinear = 4;

std::uint64_t bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

/// An independent acyclicity check (Kahn's algorithm over every link gene).
bool acyclic(const CppnGenome& g) {
  std::map<std::uint32_t, int> in_degree;
  for (const CppnNodeGene& n : g.nodes()) {
    in_degree[n.id] = 0;
  }
  for (const CppnLinkGene& l : g.links()) {
    ++in_degree[l.to];
  }
  std::vector<std::uint32_t> ready;
  for (const auto& [id, d] : in_degree) {
    if (d == 0) {
      ready.push_back(id);
    }
  }
  std::size_t visited = 0;
  while (!ready.empty()) {
    const std::uint32_t id = ready.back();
    ready.pop_back();
    ++visited;
    for (const CppnLinkGene& l : g.links()) {
      if (l.from == id && --in_degree[l.to] == 0) {
        ready.push_back(l.to);
      }
    }
  }
  return visited == in_degree.size();
}

/// Every structural invariant, checked independently of the genome's own code, plus the
/// validation of fromRecord and an exact round trip.
::testing::AssertionResult valid(const CppnGenome& g, const CppnConfig& config = CppnConfig{}) {
  std::set<std::uint32_t> ids;
  for (const CppnNodeGene& n : g.nodes()) {
    ids.insert(n.id);
  }
  for (std::uint32_t id = 0; id < cppn::kFirstHiddenId; ++id) {
    if (ids.count(id) == 0) {
      return ::testing::AssertionFailure() << "fixed node " << id << " missing";
    }
  }
  for (const CppnLinkGene& l : g.links()) {
    if (ids.count(l.from) == 0 || ids.count(l.to) == 0) {
      return ::testing::AssertionFailure() << "dangling link " << l.innovation;
    }
    if (l.from == l.to) {
      return ::testing::AssertionFailure() << "self-loop " << l.innovation;
    }
    if (std::abs(l.weight) > config.max_weight) {
      return ::testing::AssertionFailure() << "weight " << l.weight << " beyond max_weight";
    }
  }
  if (!acyclic(g)) {
    return ::testing::AssertionFailure() << "the links have a cycle";
  }
  try {
    const CppnGenome back = CppnGenome::fromRecord(g.toRecord());
    if (back != g) {
      return ::testing::AssertionFailure() << "round trip changed the genome";
    }
  } catch (const std::invalid_argument& e) {
    return ::testing::AssertionFailure() << "fromRecord rejected it: " << e.what();
  }
  return ::testing::AssertionSuccess();
}

std::string rejection(const CppnGenomeRecord& r) {
  try {
    CppnGenome::fromRecord(r);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// The fixed nodes only, no links.
CppnGenomeRecord fixedNodesRecord() {
  CppnGenomeRecord r;
  for (std::uint32_t id = 0; id < cppn::kFirstHiddenId; ++id) {
    r.node_ids.push_back(id);
    r.node_kinds.push_back(id == 0 ? kBiasKind : id < 5 ? kInputKind : kOutputKind);
    r.node_activations.push_back(id < 5 ? kLinear : kTanh);
  }
  return r;
}

void addNode(CppnGenomeRecord& r, std::uint32_t id, std::uint8_t activation) {
  r.node_ids.push_back(id);
  r.node_kinds.push_back(kHiddenKind);
  r.node_activations.push_back(activation);
}

void addLink(CppnGenomeRecord& r, std::uint32_t innovation, std::uint32_t from, std::uint32_t to, double weight,
             bool enabled = true) {
  r.link_innovations.push_back(innovation);
  r.link_from.push_back(from);
  r.link_to.push_back(to);
  r.link_weights.push_back(weight);
  r.link_enabled.push_back(enabled ? 1 : 0);
}

/// `c` with the uniform operator set, whose operators these tests check one by one
/// (test_cppn_multineat.cpp checks MultiNEAT's).
CppnConfig uniformOps(CppnConfig c = CppnConfig{}) {
  c.mutation_operator = lamarck::CppnMutationOperator::kUniform;
  return c;
}

/// A configuration that makes structural mutations frequent, to reach large genomes quickly.
CppnConfig structuralConfig() {
  CppnConfig c;
  c.add_neuron_prob = 0.3;
  c.add_link_prob = 0.3;
  c.remove_link_prob = 0.2;
  c.mutate_weights_prob = 0.1;
  c.mutate_activation_prob = 0.1;
  return c;
}

}  // namespace

TEST(CppnActivations, ValuesWithSlopeOne) {
  EXPECT_DOUBLE_EQ(lamarck::applyActivation(CppnActivation::kTanh, 1.0, 0.5), std::tanh(0.5));
  EXPECT_EQ(lamarck::applyActivation(CppnActivation::kSignedStep, 1.0, 0.1), 1.0);
  EXPECT_EQ(lamarck::applyActivation(CppnActivation::kSignedStep, 1.0, 0.0), -1.0);
  EXPECT_EQ(lamarck::applyActivation(CppnActivation::kSignedStep, 1.0, -3.0), -1.0);
  EXPECT_EQ(lamarck::applyActivation(CppnActivation::kSignedGauss, 1.0, 0.0), 1.0);
  EXPECT_NEAR(lamarck::applyActivation(CppnActivation::kSignedGauss, 1.0, 10.0), -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(lamarck::applyActivation(CppnActivation::kSignedSine, 1.0, 0.7), std::sin(0.7));
  EXPECT_EQ(lamarck::applyActivation(CppnActivation::kLinear, 1.0, -2.5), -2.5);
}

TEST(CppnActivations, SlopeScalesTheArgumentOfTanhGaussAndSine) {
  // MultiNEAT: tanh(A x), 2 exp(-A x^2) - 1, sin(A x); step and linear ignore A.
  EXPECT_DOUBLE_EQ(lamarck::applyActivation(CppnActivation::kTanh, 3.025, 0.2), std::tanh(0.605));
  EXPECT_DOUBLE_EQ(lamarck::applyActivation(CppnActivation::kSignedGauss, 4.0, 0.5), 2.0 * std::exp(-1.0) - 1.0);
  EXPECT_DOUBLE_EQ(lamarck::applyActivation(CppnActivation::kSignedSine, 0.5, 1.2), std::sin(0.6));
  EXPECT_EQ(lamarck::applyActivation(CppnActivation::kSignedStep, 6.0, -0.01), -1.0);
  EXPECT_EQ(lamarck::applyActivation(CppnActivation::kLinear, 6.0, 0.3), 0.3);
}

TEST(CppnGenome, MinimalIsFullyConnectedWithZeroWeights) {
  InnovationDatabase db;
  const CppnGenome g = CppnGenome::minimal(db);
  EXPECT_EQ(g.nodes().size(), 10U);
  EXPECT_EQ(g.links().size(), 25U);
  EXPECT_EQ(g.hiddenCount(), 0);
  for (const CppnLinkGene& l : g.links()) {
    EXPECT_EQ(l.weight, 0.0);
    EXPECT_TRUE(l.enabled);
  }
  EXPECT_EQ(db.nextInnovation(), 25U);
  const auto out = g.evaluate(lamarck::cppnInputs(1, 2, 3, 4));
  for (double o : out) {
    EXPECT_EQ(o, 0.0);
  }
  EXPECT_TRUE(valid(g));
  // A second genome reuses the same 25 innovations.
  const CppnGenome h = CppnGenome::minimal(db);
  EXPECT_EQ(db.nextInnovation(), 25U);
  EXPECT_EQ(g, h);
}

TEST(CppnGenome, EvaluatesInTopologicalOrder) {
  CppnGenomeRecord r = fixedNodesRecord();
  addNode(r, 10, static_cast<std::uint8_t>(CppnActivation::kSignedSine));
  addNode(r, 11, static_cast<std::uint8_t>(CppnActivation::kLinear));
  // Listed out of order on purpose: node 11 feeds node 10, which feeds the hinge output.
  addLink(r, 40, 10, 7, 0.5);
  addLink(r, 41, 1, 11, 2.0);
  addLink(r, 42, 11, 10, 1.5);
  addLink(r, 43, 0, 5, -1.0);
  addLink(r, 44, 2, 6, 100.0, false);  // disabled: no effect
  addLink(r, 45, 4, 8, 0.25);
  const CppnGenome g = CppnGenome::fromRecord(r);
  const double x = 0.3;
  const auto out = g.evaluate(lamarck::cppnInputs(x, 0.7, -1.0, 2.0));
  EXPECT_EQ(out[cppn::kOutputEmpty], std::tanh(-1.0));
  EXPECT_EQ(out[cppn::kOutputBrick], std::tanh(0.0));
  EXPECT_EQ(out[cppn::kOutputHinge], std::tanh(0.5 * std::sin(1.5 * (2.0 * x))));
  EXPECT_EQ(out[cppn::kOutputRotation0], std::tanh(0.5));
  EXPECT_EQ(out[cppn::kOutputRotation90], 0.0);
}

TEST(CppnGenome, RandomGenomesAreValidAndVaried) {
  const CppnConfig config;
  std::set<std::vector<std::uint64_t>> distinct;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    InnovationDatabase db;
    Rng rng(seed);
    const CppnGenome g = CppnGenome::random(db, rng, config);
    ASSERT_TRUE(valid(g, config)) << "seed " << seed;
    std::vector<std::uint64_t> weights;
    for (const CppnLinkGene& l : g.links()) {
      weights.push_back(bits(l.weight));
    }
    distinct.insert(weights);
  }
  EXPECT_GT(distinct.size(), 290U);
}

TEST(CppnGenome, RandomIsDeterministicForASeed) {
  const CppnConfig config;
  InnovationDatabase db1;
  InnovationDatabase db2;
  Rng r1(42);
  Rng r2(42);
  EXPECT_EQ(CppnGenome::random(db1, r1, config), CppnGenome::random(db2, r2, config));
}

TEST(CppnMutation, AddLinkAddsOneFeedForwardLink) {
  const CppnConfig config;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    InnovationDatabase db;
    Rng rng(seed);
    CppnGenome g = CppnGenome::random(db, rng, structuralConfig());
    for (int k = 0; k < 30; ++k) {
      const CppnGenome before = g;
      if (!g.applyMutation(CppnMutation::kAddLink, db, rng, uniformOps(config))) {
        EXPECT_EQ(g, before);
        break;
      }
      ASSERT_EQ(g.links().size(), before.links().size() + 1);
      ASSERT_TRUE(valid(g, config)) << "seed " << seed << " step " << k;
      for (const CppnLinkGene& l : g.links()) {
        if (before.findLink(l.innovation) == nullptr) {
          EXPECT_LE(std::abs(l.weight), config.weight_replacement_max_power);
          EXPECT_TRUE(l.enabled);
          EXPECT_NE(g.findNode(l.from)->kind, CppnNodeKind::kOutput);
          EXPECT_TRUE(g.findNode(l.to)->kind == CppnNodeKind::kOutput ||
                      g.findNode(l.to)->kind == CppnNodeKind::kHidden);
        }
      }
    }
  }
}

TEST(CppnMutation, AddLinkSaturatesWithoutCycles) {
  const CppnConfig config;
  InnovationDatabase db;
  Rng rng(7);
  CppnGenome g = CppnGenome::random(db, rng, config);
  for (int k = 0; k < 6; ++k) {
    ASSERT_TRUE(g.applyMutation(CppnMutation::kAddNeuron, db, rng, uniformOps()));
  }
  int added = 0;
  while (g.applyMutation(CppnMutation::kAddLink, db, rng, uniformOps(config))) {
    ++added;
    ASSERT_TRUE(valid(g, config));
  }
  EXPECT_GT(added, 0);
  // Saturated: every allowed pair is linked, in one direction or the other.
  for (const CppnNodeGene& a : g.nodes()) {
    for (const CppnNodeGene& b : g.nodes()) {
      if (a.id >= b.id || (a.kind == CppnNodeKind::kOutput && b.kind == CppnNodeKind::kOutput)) {
        continue;
      }
      const bool a_source = a.kind == CppnNodeKind::kInput || a.kind == CppnNodeKind::kBias;
      const bool b_source = b.kind == CppnNodeKind::kInput || b.kind == CppnNodeKind::kBias;
      if (a_source && b_source) {
        continue;
      }
      bool linked = false;
      for (const CppnLinkGene& l : g.links()) {
        linked = linked || (l.from == a.id && l.to == b.id) || (l.from == b.id && l.to == a.id);
      }
      EXPECT_TRUE(linked) << a.id << " and " << b.id;
    }
  }
}

TEST(CppnMutation, RemoveLinkRemovesOneAndStrandsNoHiddenNode) {
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    InnovationDatabase db;
    Rng rng(seed);
    CppnGenome g = CppnGenome::random(db, rng, structuralConfig());
    for (int k = 0; k < 40; ++k) {
      const CppnGenome before = g;
      if (!g.applyMutation(CppnMutation::kRemoveLink, db, rng, uniformOps())) {
        EXPECT_EQ(g, before);
        break;
      }
      ASSERT_EQ(g.links().size() + 1, before.links().size());
      ASSERT_TRUE(valid(g)) << "seed " << seed << " step " << k;
      ASSERT_FALSE(g.links().empty());
      for (const CppnNodeGene& n : g.nodes()) {
        if (n.kind != CppnNodeKind::kHidden) {
          continue;
        }
        int in = 0;
        int out = 0;
        for (const CppnLinkGene& l : g.links()) {
          in += l.to == n.id ? 1 : 0;
          out += l.from == n.id ? 1 : 0;
        }
        EXPECT_GT(in, 0) << "hidden node " << n.id << " has no input";
        EXPECT_GT(out, 0) << "hidden node " << n.id << " has no output";
      }
    }
  }
}

TEST(CppnMutation, AddNeuronSplitsAnEnabledLink) {
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    InnovationDatabase db;
    Rng rng(seed);
    CppnGenome g = CppnGenome::random(db, rng, CppnConfig{});
    for (int k = 0; k < 10; ++k) {
      const CppnGenome before = g;
      ASSERT_TRUE(g.applyMutation(CppnMutation::kAddNeuron, db, rng, uniformOps()));
      ASSERT_TRUE(valid(g)) << "seed " << seed << " step " << k;
      ASSERT_EQ(g.nodes().size(), before.nodes().size() + 1);
      ASSERT_EQ(g.links().size(), before.links().size() + 2);
      // Exactly one link went from enabled to disabled, and it is bridged by the new node.
      const CppnLinkGene* split = nullptr;
      for (const CppnLinkGene& l : before.links()) {
        if (l.enabled && !g.findLink(l.innovation)->enabled) {
          ASSERT_EQ(split, nullptr);
          split = &l;
        }
      }
      ASSERT_NE(split, nullptr);
      EXPECT_NE(before.findNode(split->from)->kind, CppnNodeKind::kBias);
      std::uint32_t node = 0;
      for (const CppnNodeGene& n : g.nodes()) {
        if (!before.hasNode(n.id)) {
          node = n.id;
          EXPECT_EQ(n.kind, CppnNodeKind::kHidden);
        }
      }
      int bridged = 0;
      for (const CppnLinkGene& l : g.links()) {
        if (before.findLink(l.innovation) != nullptr) {
          continue;
        }
        if (l.from == split->from && l.to == node) {
          EXPECT_EQ(l.weight, 1.0);
          ++bridged;
        } else if (l.from == node && l.to == split->to) {
          EXPECT_EQ(bits(l.weight), bits(split->weight));
          ++bridged;
        }
      }
      EXPECT_EQ(bridged, 2);
    }
  }
}

TEST(CppnMutation, AddNeuronDrawsEveryActivation) {
  std::map<CppnActivation, int> seen;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    InnovationDatabase db;
    Rng rng(seed);
    CppnGenome g = CppnGenome::minimal(db);
    ASSERT_TRUE(g.applyMutation(CppnMutation::kAddNeuron, db, rng, uniformOps()));
    ++seen[g.findNode(cppn::kFirstHiddenId)->activation];
  }
  ASSERT_EQ(seen.size(), 5U);
  for (const auto& [activation, count] : seen) {
    EXPECT_GT(count, 60) << lamarck::activationName(activation);  // 100 expected each
  }
}

TEST(CppnMutation, WeightsArePerturbedOrReplacedAndClamped) {
  CppnConfig config;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    InnovationDatabase db;
    Rng rng(seed);
    CppnGenome g = CppnGenome::random(db, rng, config);
    for (int k = 0; k < 20; ++k) {
      const CppnGenome before = g;
      ASSERT_TRUE(g.applyMutation(CppnMutation::kWeights, db, rng, uniformOps(config)));
      ASSERT_TRUE(valid(g, config));
      ASSERT_EQ(g.links().size(), before.links().size());
      for (std::size_t i = 0; i < g.links().size(); ++i) {
        const double w = g.links()[i].weight;
        const double old = before.links()[i].weight;
        const bool perturbed = std::abs(w - old) <= config.weight_mutation_max_power + 1e-12;
        const bool replaced = std::abs(w) <= config.weight_replacement_max_power;
        EXPECT_TRUE(perturbed || replaced) << old << " -> " << w;
        EXPECT_EQ(g.links()[i].enabled, before.links()[i].enabled);
      }
    }
  }
  // Clamping: a tiny max_weight bounds every weight.
  config.max_weight = 0.05;
  InnovationDatabase db;
  Rng rng(3);
  CppnGenome g = CppnGenome::minimal(db);
  for (int k = 0; k < 30; ++k) {
    g.applyMutation(CppnMutation::kWeights, db, rng, uniformOps(config));
  }
  for (const CppnLinkGene& l : g.links()) {
    EXPECT_LE(std::abs(l.weight), 0.05);
  }
}

TEST(CppnMutation, ActivationChangeTouchesOneHiddenNode) {
  InnovationDatabase db;
  Rng rng(11);
  CppnGenome g = CppnGenome::minimal(db);
  EXPECT_FALSE(g.applyMutation(CppnMutation::kActivation, db, rng, uniformOps()));  // no hidden node yet
  for (int k = 0; k < 4; ++k) {
    ASSERT_TRUE(g.applyMutation(CppnMutation::kAddNeuron, db, rng, uniformOps()));
  }
  for (int k = 0; k < 200; ++k) {
    const CppnGenome before = g;
    ASSERT_TRUE(g.applyMutation(CppnMutation::kActivation, db, rng, uniformOps()));
    ASSERT_TRUE(valid(g));
    int changed = 0;
    for (std::size_t i = 0; i < g.nodes().size(); ++i) {
      if (g.nodes()[i].activation != before.nodes()[i].activation) {
        ++changed;
        EXPECT_EQ(g.nodes()[i].kind, CppnNodeKind::kHidden);
      }
    }
    EXPECT_EQ(changed, 1);
    EXPECT_EQ(g.links(), before.links());
  }
}

TEST(CppnMutation, ManyRandomSequencesStayValid) {
  for (const CppnConfig& config : {CppnConfig{}, structuralConfig()}) {
    for (std::uint64_t seed = 0; seed < 150; ++seed) {
      InnovationDatabase db;
      Rng rng(seed + 1000);
      CppnGenome g = CppnGenome::random(db, rng, config);
      for (int k = 0; k < 150; ++k) {
        ASSERT_TRUE(g.mutate(db, rng, config).has_value());
        ASSERT_TRUE(valid(g, config)) << "seed " << seed << " step " << k;
      }
    }
  }
}

TEST(CppnMutation, RouletteFollowsTheProbabilities) {
  const CppnConfig config = uniformOps();
  InnovationDatabase db;
  Rng rng(5);
  CppnGenome g = CppnGenome::random(db, rng, config);
  for (int k = 0; k < 5; ++k) {
    g.applyMutation(CppnMutation::kAddNeuron, db, rng, uniformOps());  // so that every operator is possible
  }
  std::map<CppnMutation, int> count;
  constexpr int kDraws = 20000;
  for (int k = 0; k < kDraws; ++k) {
    CppnGenome copy = g;
    ++count[*copy.mutate(db, rng, config)];
  }
  const double total = config.add_neuron_prob + config.add_link_prob + config.remove_link_prob +
                       config.mutate_weights_prob + config.mutate_activation_prob;
  const std::map<CppnMutation, double> expected{
      {CppnMutation::kAddNeuron, config.add_neuron_prob / total},
      {CppnMutation::kAddLink, config.add_link_prob / total},
      {CppnMutation::kRemoveLink, config.remove_link_prob / total},
      {CppnMutation::kWeights, config.mutate_weights_prob / total},
      {CppnMutation::kActivation, config.mutate_activation_prob / total},
  };
  for (const auto& [mutation, p] : expected) {
    const double share = static_cast<double>(count[mutation]) / kDraws;
    EXPECT_NEAR(share, p, 4.0 * std::sqrt(p * (1 - p) / kDraws) + 1e-3) << lamarck::mutationName(mutation);
  }
}

TEST(CppnMutation, NothingHappensWithZeroProbabilities) {
  CppnConfig config;
  config.add_neuron_prob = config.add_link_prob = config.remove_link_prob = 0.0;
  config.mutate_weights_prob = config.mutate_activation_prob = 0.0;
  InnovationDatabase db;
  Rng rng(1);
  CppnGenome g = CppnGenome::minimal(db);
  const CppnGenome before = g;
  EXPECT_FALSE(g.mutate(db, rng, config).has_value());
  EXPECT_EQ(g, before);
  // An operator that is never possible (activation change without hidden nodes) is not applied
  // forever: mutate() gives up.
  config.mutate_activation_prob = 1.0;
  EXPECT_FALSE(g.mutate(db, rng, config).has_value());
  EXPECT_EQ(g, before);
}

TEST(CppnInnovations, SameSplitInTwoGenomesGetsTheSameNumbers) {
  const CppnConfig config;
  InnovationDatabase db;
  Rng rng_a(1);
  Rng rng_b(2);
  const CppnGenome a0 = CppnGenome::random(db, rng_a, config);
  const CppnGenome b0 = CppnGenome::random(db, rng_b, config);
  ASSERT_NE(a0, b0);
  CppnGenome a = a0;
  ASSERT_TRUE(a.applyMutation(CppnMutation::kAddNeuron, db, rng_a, uniformOps()));
  const std::uint32_t nodes_after_a = db.nextNodeId();
  const std::uint32_t innovations_after_a = db.nextInnovation();
  const CppnLinkGene* split_a = nullptr;
  for (const CppnLinkGene& l : a0.links()) {
    if (l.enabled && !a.findLink(l.innovation)->enabled) {
      split_a = &l;
    }
  }
  ASSERT_NE(split_a, nullptr);
  // Split the same link in b (trying seeds until b picks it).
  bool found = false;
  for (std::uint64_t seed = 0; seed < 2000 && !found; ++seed) {
    CppnGenome b = b0;
    Rng rng(seed);
    InnovationDatabase db_copy = db;
    ASSERT_TRUE(b.applyMutation(CppnMutation::kAddNeuron, db_copy, rng, uniformOps()));
    const CppnLinkGene* split_b = b.findLink(split_a->innovation);
    if (split_b == nullptr || split_b->enabled || !b0.findLink(split_a->innovation)->enabled) {
      continue;
    }
    found = true;
    EXPECT_EQ(db_copy.nextNodeId(), nodes_after_a) << "a new node id for the same split";
    EXPECT_EQ(db_copy.nextInnovation(), innovations_after_a) << "new innovations for the same split";
    // The new node and links are identical in both genomes (activation aside).
    std::set<std::uint32_t> new_a;
    std::set<std::uint32_t> new_b;
    for (const CppnLinkGene& l : a.links()) {
      if (a0.findLink(l.innovation) == nullptr) {
        new_a.insert(l.innovation);
      }
    }
    for (const CppnLinkGene& l : b.links()) {
      if (b0.findLink(l.innovation) == nullptr) {
        new_b.insert(l.innovation);
      }
    }
    EXPECT_EQ(new_a, new_b);
    EXPECT_EQ(new_a.size(), 2U);
    EXPECT_TRUE(b.hasNode(nodes_after_a - 1));
    EXPECT_TRUE(a.hasNode(nodes_after_a - 1));
  }
  EXPECT_TRUE(found);
}

TEST(CppnInnovations, SameLinkGetsTheSameInnovation) {
  InnovationDatabase db;
  CppnGenome::minimal(db);
  const std::uint32_t first = db.linkInnovation(3, 10);
  EXPECT_EQ(db.linkInnovation(3, 10), first);
  EXPECT_NE(db.linkInnovation(10, 3), first);
  EXPECT_EQ(db.linkInnovation(0, 5), 0U);  // the minimal genome's first link
  EXPECT_EQ(db.findLink(3, 10), first);
  EXPECT_FALSE(db.findLink(4, 11).has_value());
}

TEST(CppnInnovations, SplitOfALinkAGenomeAlreadySplitGetsAFreshNode) {
  InnovationDatabase db;
  const auto none = [](std::uint32_t) { return false; };
  const std::uint32_t n1 = db.splitNode(1, 5, none);
  EXPECT_EQ(db.splitNode(1, 5, none), n1);
  const std::uint32_t n2 = db.splitNode(1, 5, [n1](std::uint32_t id) { return id == n1; });
  EXPECT_NE(n2, n1);
  EXPECT_EQ(db.splitNode(1, 5, [n1](std::uint32_t id) { return id == n1; }), n2);
  EXPECT_NE(db.splitNode(2, 5, none), n1);
}

TEST(CppnInnovations, PopulationAgreesOnEveryNumber) {
  const CppnConfig config = structuralConfig();
  InnovationDatabase db;
  std::vector<CppnGenome> population;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    Rng rng(seed);
    population.push_back(CppnGenome::random(db, rng, config));
  }
  Rng rng(99);
  for (int round = 0; round < 40; ++round) {
    for (CppnGenome& g : population) {
      g.mutate(db, rng, config);
    }
    // Some crossover between neighbours.
    for (std::size_t i = 0; i + 1 < population.size(); i += 5) {
      population[i] = CppnGenome::crossover(population[i], population[i + 1], rng.bernoulli(0.5), rng);
    }
  }
  std::map<std::uint32_t, std::pair<std::uint32_t, std::uint32_t>> by_innovation;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> by_connection;
  for (const CppnGenome& g : population) {
    ASSERT_TRUE(valid(g, config));
    for (const CppnLinkGene& l : g.links()) {
      const auto connection = std::make_pair(l.from, l.to);
      const auto [it, fresh] = by_innovation.emplace(l.innovation, connection);
      EXPECT_EQ(it->second, connection) << "innovation " << l.innovation << " means two links";
      const auto [jt, fresh2] = by_connection.emplace(connection, l.innovation);
      EXPECT_EQ(jt->second, l.innovation) << "link " << l.from << "->" << l.to << " has two innovations";
      EXPECT_EQ(db.findLink(l.from, l.to), l.innovation);
    }
  }
  // Every hidden node id comes from a recorded split.
  const lamarck::InnovationRecord record = db.toRecord();
  const std::set<std::uint32_t> split_nodes(record.split_node.begin(), record.split_node.end());
  for (const CppnGenome& g : population) {
    for (const CppnNodeGene& n : g.nodes()) {
      if (n.kind == CppnNodeKind::kHidden) {
        EXPECT_EQ(split_nodes.count(n.id), 1U) << n.id;
      }
    }
  }
}

TEST(CppnInnovations, DatabaseRecordRoundTrips) {
  const CppnConfig config = structuralConfig();
  InnovationDatabase db;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    Rng rng(seed);
    CppnGenome::random(db, rng, config);
  }
  const lamarck::InnovationRecord r = db.toRecord();
  InnovationDatabase back = InnovationDatabase::fromRecord(r);
  EXPECT_EQ(back.toRecord().link_innovations, r.link_innovations);
  EXPECT_EQ(back.toRecord().split_node, r.split_node);
  EXPECT_EQ(back.nextInnovation(), db.nextInnovation());
  EXPECT_EQ(back.nextNodeId(), db.nextNodeId());
  // Continuing from the restored database gives the same genomes as from the original.
  Rng r1(77);
  Rng r2(77);
  EXPECT_EQ(CppnGenome::random(db, r1, config), CppnGenome::random(back, r2, config));

  lamarck::InnovationRecord bad = r;
  bad.link_to.pop_back();
  EXPECT_THROW(InnovationDatabase::fromRecord(bad), std::invalid_argument);
  bad = r;
  bad.link_innovations[1] = bad.link_innovations[0];
  EXPECT_THROW(InnovationDatabase::fromRecord(bad), std::invalid_argument);
  bad = r;
  bad.next_innovation = 3;
  EXPECT_THROW(InnovationDatabase::fromRecord(bad), std::invalid_argument);
  bad = r;
  bad.next_node_id = 2;
  EXPECT_THROW(InnovationDatabase::fromRecord(bad), std::invalid_argument);
}

TEST(CppnCrossover, ChildHoldsOnlyParentGenes) {
  const CppnConfig config = structuralConfig();
  int from_other = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    InnovationDatabase db;
    Rng rng(seed);
    CppnGenome a = CppnGenome::random(db, rng, config);
    CppnGenome b = CppnGenome::random(db, rng, config);
    for (int k = 0; k < 20; ++k) {
      a.mutate(db, rng, config);
      b.mutate(db, rng, config);
    }
    for (const bool a_is_fitter : {true, false}) {
      const CppnGenome child = CppnGenome::crossover(a, b, a_is_fitter, rng);
      ASSERT_TRUE(valid(child, config));
      const CppnGenome& fit = a_is_fitter ? a : b;
      const CppnGenome& other = a_is_fitter ? b : a;
      // The fitter parent's innovations exactly: matching, disjoint and excess genes of the
      // fitter parent, none of the other parent's disjoint or excess genes.
      ASSERT_EQ(child.links().size(), fit.links().size());
      for (const CppnLinkGene& l : child.links()) {
        const CppnLinkGene* in_fit = fit.findLink(l.innovation);
        const CppnLinkGene* in_other = other.findLink(l.innovation);
        ASSERT_NE(in_fit, nullptr) << "innovation " << l.innovation << " is not the fitter parent's";
        const bool like_fit = bits(l.weight) == bits(in_fit->weight) && l.enabled == in_fit->enabled;
        const bool like_other =
            in_other != nullptr && bits(l.weight) == bits(in_other->weight) && l.enabled == in_other->enabled;
        EXPECT_TRUE(like_fit || like_other) << "innovation " << l.innovation << " has a weight of neither parent";
        if (like_other && !like_fit) {
          ++from_other;
        }
      }
      ASSERT_EQ(child.nodes().size(), fit.nodes().size());
      for (const CppnNodeGene& n : child.nodes()) {
        const CppnNodeGene* in_fit = fit.findNode(n.id);
        const CppnNodeGene* in_other = other.findNode(n.id);
        ASSERT_NE(in_fit, nullptr);
        EXPECT_TRUE(n == *in_fit || (in_other != nullptr && n == *in_other));
      }
    }
  }
  EXPECT_GT(from_other, 0) << "matching genes never came from the less fit parent";
}

TEST(CppnCrossover, MatchingGenesComeFromBothParentsAtRandom) {
  InnovationDatabase db;
  Rng rng(4);
  CppnGenome a = CppnGenome::minimal(db);
  CppnGenome b = CppnGenome::minimal(db);
  const CppnConfig config;
  a.applyMutation(CppnMutation::kWeights, db, rng, uniformOps(config));
  b.applyMutation(CppnMutation::kWeights, db, rng, uniformOps(config));
  int from_a = 0;
  int from_b = 0;
  for (int k = 0; k < 40; ++k) {
    const CppnGenome child = CppnGenome::crossover(a, b, true, rng);
    for (std::size_t i = 0; i < child.links().size(); ++i) {
      from_a += child.links()[i] == a.links()[i] ? 1 : 0;
      from_b += child.links()[i] == b.links()[i] ? 1 : 0;
    }
  }
  EXPECT_EQ(from_a + from_b, 40 * 25);
  EXPECT_NEAR(from_a, 500, 100);
}

TEST(CppnCrossover, RejectsParentsOfDifferentRuns) {
  CppnGenomeRecord ra = fixedNodesRecord();
  addLink(ra, 0, 1, 5, 0.5);
  CppnGenomeRecord rb = fixedNodesRecord();
  addLink(rb, 0, 2, 6, 0.5);
  Rng rng(1);
  EXPECT_THROW(CppnGenome::crossover(CppnGenome::fromRecord(ra), CppnGenome::fromRecord(rb), true, rng),
               std::invalid_argument);
}

TEST(CppnRecord, RoundTripIsBitExact) {
  const CppnConfig config = structuralConfig();
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    InnovationDatabase db;
    Rng rng(seed);
    CppnGenome g = CppnGenome::random(db, rng, config);
    for (int k = 0; k < 30; ++k) {
      g.mutate(db, rng, config);
    }
    const CppnGenomeRecord r = g.toRecord();
    const CppnGenome back = CppnGenome::fromRecord(r);
    ASSERT_EQ(back, g);
    const CppnGenomeRecord r2 = back.toRecord();
    ASSERT_EQ(r2.link_weights.size(), r.link_weights.size());
    for (std::size_t i = 0; i < r.link_weights.size(); ++i) {
      ASSERT_EQ(bits(r2.link_weights[i]), bits(r.link_weights[i]));
    }
    EXPECT_EQ(r2.node_ids, r.node_ids);
    EXPECT_EQ(r2.node_kinds, r.node_kinds);
    EXPECT_EQ(r2.node_activations, r.node_activations);
    EXPECT_EQ(r2.link_innovations, r.link_innovations);
    EXPECT_EQ(r2.link_from, r.link_from);
    EXPECT_EQ(r2.link_to, r.link_to);
    EXPECT_EQ(r2.link_enabled, r.link_enabled);
    const auto in = lamarck::cppnInputs(0.5, -1, 2, 3);
    const auto o1 = g.evaluate(in);
    const auto o2 = back.evaluate(in);
    for (std::size_t i = 0; i < o1.size(); ++i) {
      EXPECT_EQ(bits(o1[i]), bits(o2[i]));
    }
  }
}

TEST(CppnRecord, AcceptsAnyOrderOfGenes) {
  CppnGenomeRecord r = fixedNodesRecord();
  addNode(r, 10, kLinear);
  addLink(r, 30, 10, 6, 0.25);
  addLink(r, 3, 1, 10, -0.5);
  std::reverse(r.node_ids.begin(), r.node_ids.end());
  std::reverse(r.node_kinds.begin(), r.node_kinds.end());
  std::reverse(r.node_activations.begin(), r.node_activations.end());
  const CppnGenome g = CppnGenome::fromRecord(r);
  EXPECT_EQ(g.nodes().front().id, 0U);
  // Nodes are sorted by id; links keep the genome's own order, which mutation depends on.
  EXPECT_EQ(g.links().front().innovation, 30U);
  EXPECT_EQ(g.links().back().innovation, 3U);
  EXPECT_TRUE(valid(g));
}

TEST(CppnRecord, RejectsMalformedRecords) {
  const CppnGenomeRecord base = [] {
    CppnGenomeRecord r = fixedNodesRecord();
    addNode(r, 10, kLinear);
    addNode(r, 11, kTanh);
    addLink(r, 1, 1, 10, 0.5);
    addLink(r, 2, 10, 11, 0.5);
    addLink(r, 3, 11, 7, 0.5);
    return r;
  }();
  ASSERT_EQ(rejection(base), "");
  const auto expectRejected = [](const CppnGenomeRecord& r, const std::string& words) {
    const std::string message = rejection(r);
    EXPECT_NE(message.find(words), std::string::npos) << "expected '" << words << "', got '" << message << "'";
  };
  CppnGenomeRecord r = base;
  r.node_kinds.pop_back();
  expectRejected(r, "node arrays differ in length");
  r = base;
  r.link_weights.pop_back();
  expectRejected(r, "link arrays differ in length");
  r = base;
  r.node_kinds[10] = 9;
  expectRejected(r, "unknown kind 9");
  r = base;
  r.node_activations[10] = 17;
  expectRejected(r, "unknown activation 17");
  r = base;
  r.node_ids[11] = 10;
  expectRejected(r, "duplicate node id 10");
  r = base;
  r.node_ids[3] = 12;
  r.node_kinds[3] = kHiddenKind;
  expectRejected(r, "fixed node 3 (input) is missing");
  r = base;
  r.node_kinds[6] = kHiddenKind;
  expectRejected(r, "must be output");
  r = base;
  r.node_activations[6] = kLinear;
  expectRejected(r, "has activation linear, not tanh");
  r = base;
  r.link_to[2] = 99;
  expectRejected(r, "dangling: node 99 does not exist");
  r = base;
  r.link_from[0] = 42;
  expectRejected(r, "dangling: node 42 does not exist");
  r = base;
  addLink(r, 4, 10, 10, 1.0);
  expectRejected(r, "self-loop");
  r = base;
  addLink(r, 4, 10, 2, 1.0);
  expectRejected(r, "leads into input node 2");
  r = base;
  addLink(r, 4, 11, 0, 1.0);
  expectRejected(r, "leads into bias node 0");
  r = base;
  addLink(r, 4, 7, 10, 1.0);
  expectRejected(r, "leaves output node 7");
  r = base;
  addLink(r, 2, 3, 8, 1.0);
  expectRejected(r, "duplicate link innovation 2");
  r = base;
  addLink(r, 4, 10, 11, 1.0);
  expectRejected(r, "duplicates another link between the same nodes");
  r = base;
  addLink(r, 4, 11, 10, 1.0);  // 10 -> 11 -> 10
  expectRejected(r, "cycle");
  r = base;
  addNode(r, 12, kTanh);
  addLink(r, 4, 11, 12, 1.0);
  addLink(r, 5, 12, 10, 1.0, false);  // a disabled link closes the loop: still rejected
  expectRejected(r, "cycle (no recurrence allowed): 10 -> 11 -> 12 -> 10");
  r = base;
  r.link_weights[1] = std::nan("");
  expectRejected(r, "non-finite weight");
  r = base;
  r.link_weights[1] = -INFINITY;
  expectRejected(r, "non-finite weight");
  r = base;
  r.link_enabled[0] = 2;
  expectRejected(r, "enabled flag 2");
}
