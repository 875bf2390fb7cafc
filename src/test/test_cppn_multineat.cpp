// The body genome's MultiNEAT operator set (cppn.mutation_operator = multineat), the slopes and
// the bias input, on hand-made genomes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lamarck_core/cppn_genome.hpp"

using lamarck::CppnActivation;
using lamarck::CppnBiasInput;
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

/// A genome of the minimal structure plus `extra` links, each through a new hidden node made by
/// the split of an input-output link (so the genome stays valid), all weights `weight`.
CppnGenome withExtraLinks(InnovationDatabase& db, int extra_splits, double weight, const CppnConfig& config) {
  CppnGenome g = CppnGenome::minimal(db, config);
  Rng rng(3);
  for (int k = 0; k < extra_splits; ++k) {
    EXPECT_TRUE(g.applyMutation(CppnMutation::kAddNeuron, db, rng, config));
  }
  CppnGenomeRecord r = g.toRecord();
  std::fill(r.link_weights.begin(), r.link_weights.end(), weight);
  return CppnGenome::fromRecord(r);
}

CppnConfig onlyWeights(CppnConfig c = CppnConfig{}) {
  c.add_neuron_prob = c.add_link_prob = c.remove_link_prob = c.mutate_activation_prob = c.mutate_slope_prob = 0.0;
  c.mutate_weights_prob = 1.0;
  return c;
}

}  // namespace

TEST(CppnMultiNeat, TheDefaultsAreTheOriginalCodes) {
  const CppnConfig config;
  EXPECT_EQ(config.mutation_operator, lamarck::CppnMutationOperator::kMultiNeat);
  EXPECT_EQ(config.bias_input, CppnBiasInput::kChainLength);
  EXPECT_EQ(config.severe_mutation_prob, 0.25);
  EXPECT_EQ(config.min_activation_slope, 0.05);
  EXPECT_EQ(config.max_activation_slope, 6.0);
}

TEST(CppnMultiNeat, SevereWeightMutationChangesNothingButSucceeds) {
  CppnConfig config = onlyWeights();
  config.severe_mutation_prob = 1.0;
  InnovationDatabase db;
  Rng rng(1);
  const CppnGenome parent = withExtraLinks(db, 3, 0.5, config);
  CppnGenome child = parent;
  EXPECT_TRUE(child.applyMutation(CppnMutation::kWeights, db, rng, config));
  EXPECT_EQ(child, parent);
  // With no severe mutation every link moves.
  config.severe_mutation_prob = 0.0;
  ASSERT_TRUE(child.applyMutation(CppnMutation::kWeights, db, rng, config));
  for (std::size_t i = 0; i < child.links().size(); ++i) {
    EXPECT_NE(child.links()[i].weight, parent.links()[i].weight) << "link " << i;
  }
}

TEST(CppnMultiNeat, AboutAQuarterOfWeightMutationsAreNoOps) {
  const CppnConfig config = onlyWeights();
  InnovationDatabase db;
  Rng rng(9);
  const CppnGenome parent = withExtraLinks(db, 2, 0.5, config);
  constexpr int kTrials = 4000;
  int unchanged = 0;
  for (int t = 0; t < kTrials; ++t) {
    CppnGenome child = parent;
    ASSERT_TRUE(child.mutate(db, rng, config));
    unchanged += child == parent ? 1 : 0;
  }
  // Binomial(4000, 0.25): standard deviation 0.0068.
  EXPECT_NEAR(static_cast<double>(unchanged) / kTrials, config.severe_mutation_prob, 0.03);
}

TEST(CppnMultiNeat, TheNewestLinksAreAlwaysRedrawn) {
  CppnConfig config = onlyWeights();
  config.severe_mutation_prob = 0.0;
  config.weight_replacement_rate = 0.0;  // everything before the tail is perturbed
  InnovationDatabase db;
  Rng rng(5);
  // 25 + 2 * 8 - 8 = 33 links (each split deletes one link and adds two).
  const CppnGenome parent = withExtraLinks(db, 8, 5.0, config);
  const std::size_t n = parent.links().size();
  ASSERT_EQ(n, 33U);
  const auto tail = std::max<std::size_t>(static_cast<std::size_t>(0.8 * static_cast<double>(n)), 25);
  ASSERT_EQ(tail, 26U);
  CppnGenome child = parent;
  ASSERT_TRUE(child.applyMutation(CppnMutation::kWeights, db, rng, config));
  for (std::size_t i = 0; i < n; ++i) {
    const double w = child.links()[i].weight;
    if (i >= tail) {
      EXPECT_LE(std::abs(w), config.weight_replacement_max_power) << "tail link " << i;
    } else {
      EXPECT_LE(std::abs(w - 5.0), config.weight_mutation_max_power) << "link " << i;
    }
  }
}

TEST(CppnMultiNeat, AMinimalGenomeHasNoTail) {
  CppnConfig config = onlyWeights();
  config.severe_mutation_prob = 0.0;
  config.weight_replacement_rate = 0.0;
  InnovationDatabase db;
  Rng rng(6);
  const CppnGenome parent = withExtraLinks(db, 0, 5.0, config);
  CppnGenome child = parent;
  ASSERT_TRUE(child.applyMutation(CppnMutation::kWeights, db, rng, config));
  for (const CppnLinkGene& l : child.links()) {
    EXPECT_LE(std::abs(l.weight - 5.0), config.weight_mutation_max_power);
  }
}

TEST(CppnMultiNeat, HiddenSlopesAreDrawnInTheRangeAndOutputsTakeItsMiddle) {
  const CppnConfig config;
  InnovationDatabase db;
  Rng rng(11);
  CppnGenome g = CppnGenome::minimal(db, config);
  for (const CppnNodeGene& n : g.nodes()) {
    if (n.kind == CppnNodeKind::kOutput) {
      EXPECT_DOUBLE_EQ(n.slope, 3.025);
    }
  }
  double sum = 0.0;
  int count = 0;
  for (int k = 0; k < 400; ++k) {
    ASSERT_TRUE(g.applyMutation(CppnMutation::kAddNeuron, db, rng, config));
  }
  for (const CppnNodeGene& n : g.nodes()) {
    if (n.kind == CppnNodeKind::kHidden) {
      EXPECT_GE(n.slope, config.min_activation_slope);
      EXPECT_LE(n.slope, config.max_activation_slope);
      sum += n.slope;
      ++count;
    }
  }
  ASSERT_EQ(count, 400);
  // U(0.05, 6): mean 3.025, standard deviation of the mean of 400 draws 0.086.
  EXPECT_NEAR(sum / count, 3.025, 0.35);
}

TEST(CppnMultiNeat, SlopeMutationPerturbsHiddenSlopesWithinTheRange) {
  CppnConfig config;
  config.slope_mutation_max_power = 10.0;  // large enough to hit both bounds
  InnovationDatabase db;
  Rng rng(12);
  CppnGenome g = CppnGenome::minimal(db, config);
  // MultiNEAT reports success even without a hidden node.
  EXPECT_TRUE(g.applyMutation(CppnMutation::kSlopes, db, rng, config));
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(g.applyMutation(CppnMutation::kAddNeuron, db, rng, config));
  }
  const CppnGenome before = g;
  ASSERT_TRUE(g.applyMutation(CppnMutation::kSlopes, db, rng, config));
  for (std::size_t i = 0; i < g.nodes().size(); ++i) {
    const CppnNodeGene& n = g.nodes()[i];
    if (n.kind == CppnNodeKind::kHidden) {
      EXPECT_NE(n.slope, before.nodes()[i].slope);
      EXPECT_GE(n.slope, config.min_activation_slope);
      EXPECT_LE(n.slope, config.max_activation_slope);
    } else {
      EXPECT_EQ(n.slope, before.nodes()[i].slope);
    }
  }
}

TEST(CppnMultiNeat, TheNetworkUsesTheSlopes) {
  InnovationDatabase db;
  CppnGenomeRecord r = CppnGenome::minimal(db).toRecord();
  std::fill(r.link_weights.begin(), r.link_weights.end(), 0.0);
  r.link_weights[0] = 0.1;  // link 0: input 0 (the constant 1) -> output 5
  const CppnGenome g = CppnGenome::fromRecord(r);
  // Output 5 is tanh with slope 3.025.
  EXPECT_DOUBLE_EQ(g.evaluate(lamarck::cppnInputs(0, 0, 0, 0))[0], std::tanh(3.025 * 0.1));
  // A record without slopes (an older bag) has every slope 1.
  r.node_slopes.clear();
  EXPECT_DOUBLE_EQ(CppnGenome::fromRecord(r).evaluate(lamarck::cppnInputs(0, 0, 0, 0))[0], std::tanh(0.1));
}

TEST(CppnMultiNeat, TheChainLengthIsTheBiasAndItsLinksAreNeverSplit) {
  const CppnConfig config;
  InnovationDatabase db;
  const CppnGenome minimal = CppnGenome::minimal(db, config);
  EXPECT_EQ(minimal.biasId(), static_cast<std::uint32_t>(cppn::kInputChainLength));
  EXPECT_EQ(minimal.findNode(0)->kind, CppnNodeKind::kInput);
  EXPECT_EQ(minimal.findNode(4)->kind, CppnNodeKind::kBias);
  Rng rng(13);
  CppnGenome g = minimal;
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(g.applyMutation(CppnMutation::kAddNeuron, db, rng, config));
  }
  // No hidden node is fed from the bias (a split of a bias link would feed one).
  for (const CppnLinkGene& l : g.links()) {
    if (l.from == 4) {
      EXPECT_LT(l.to, cppn::kFirstHiddenId) << "innovation " << l.innovation;
    }
  }
  // With the constant as the bias (the project's earlier layout), node 0 takes that role.
  CppnConfig constant = config;
  constant.bias_input = CppnBiasInput::kConstant;
  InnovationDatabase db2;
  const CppnGenome h = CppnGenome::minimal(db2, constant);
  EXPECT_EQ(h.biasId(), 0U);
  EXPECT_EQ(h.findNode(4)->kind, CppnNodeKind::kInput);
  // Records keep the role.
  EXPECT_EQ(CppnGenome::fromRecord(minimal.toRecord()).biasId(), 4U);
  EXPECT_EQ(CppnGenome::fromRecord(h.toRecord()).biasId(), 0U);
}

TEST(CppnMultiNeat, AHiddenNodeFedOnlyByTheBiasIsADeadEnd) {
  InnovationDatabase db;
  const CppnGenome minimal = CppnGenome::minimal(db);
  CppnGenomeRecord r = minimal.toRecord();
  r.node_ids.push_back(10);
  r.node_kinds.push_back(static_cast<std::uint8_t>(CppnNodeKind::kHidden));
  r.node_activations.push_back(0);
  r.node_slopes.push_back(1.0);
  const auto link = [&r](std::uint32_t innovation, std::uint32_t from, std::uint32_t to) {
    r.link_innovations.push_back(innovation);
    r.link_from.push_back(from);
    r.link_to.push_back(to);
    r.link_weights.push_back(1.0);
    r.link_enabled.push_back(1);
  };
  link(100, 4, 10);  // from the bias (the chain length)
  link(101, 10, 7);
  EXPECT_TRUE(CppnGenome::fromRecord(r).failsConstraints());
  link(102, 1, 10);  // and from x
  EXPECT_FALSE(CppnGenome::fromRecord(r).failsConstraints());
}

TEST(CppnMultiNeat, RemoveLinkNeverTakesTheNewestLink) {
  CppnConfig config;
  InnovationDatabase db;
  Rng rng(14);
  const CppnGenome parent = CppnGenome::minimal(db, config);
  const CppnLinkGene newest = parent.links().back();
  for (int t = 0; t < 300; ++t) {
    CppnGenome child = parent;
    ASSERT_TRUE(child.applyMutation(CppnMutation::kRemoveLink, db, rng, config));
    ASSERT_EQ(child.links().size(), parent.links().size() - 1);
    EXPECT_EQ(child.links().back(), newest);
  }
}

TEST(CppnMultiNeat, RemoveLinkGivesUpSilentlyWhenEveryChoiceLeavesADeadEnd) {
  // Two links only, through one hidden node: removing either strands it.
  InnovationDatabase made;
  CppnGenomeRecord r = CppnGenome::minimal(made).toRecord();
  r.link_innovations = {30, 31};
  r.link_from = {1, 10};
  r.link_to = {10, 7};
  r.link_weights = {1.0, 1.0};
  r.link_enabled = {1, 1};
  r.node_ids.push_back(10);
  r.node_kinds.push_back(static_cast<std::uint8_t>(CppnNodeKind::kHidden));
  r.node_activations.push_back(0);
  r.node_slopes.push_back(1.0);
  const CppnGenome parent = CppnGenome::fromRecord(r);
  ASSERT_FALSE(parent.failsConstraints());
  CppnGenome child = parent;
  InnovationDatabase db;
  Rng rng(15);
  const CppnConfig config;
  EXPECT_TRUE(child.applyMutation(CppnMutation::kRemoveLink, db, rng, config));
  EXPECT_EQ(child, parent);
  // The uniform operator refuses instead.
  CppnConfig uniform = config;
  uniform.mutation_operator = lamarck::CppnMutationOperator::kUniform;
  EXPECT_FALSE(child.applyMutation(CppnMutation::kRemoveLink, db, rng, uniform));
}

TEST(CppnMultiNeat, AddNeuronDeletesTheLinkItSplits) {
  const CppnConfig config;
  InnovationDatabase db;
  Rng rng(16);
  const CppnGenome parent = CppnGenome::minimal(db, config);
  CppnGenome child = parent;
  ASSERT_TRUE(child.applyMutation(CppnMutation::kAddNeuron, db, rng, config));
  EXPECT_EQ(child.links().size(), parent.links().size() + 1);
  EXPECT_TRUE(std::all_of(child.links().begin(), child.links().end(), [](const CppnLinkGene& l) { return l.enabled; }));
  // The two new links come last, in the genome's order: into the node (weight 1), out of it.
  const CppnLinkGene& in = child.links()[child.links().size() - 2];
  const CppnLinkGene& out = child.links().back();
  EXPECT_EQ(in.to, out.from);
  EXPECT_EQ(in.weight, 1.0);
  EXPECT_EQ(parent.findLink(*db.findLink(in.from, out.to))->weight, out.weight);
  EXPECT_EQ(child.findLink(*db.findLink(in.from, out.to)), nullptr);
}

TEST(CppnMultiNeat, AddLinkFollowsTheSplitDepth) {
  CppnConfig config;
  InnovationDatabase db;
  Rng rng(17);
  CppnGenome g = CppnGenome::minimal(db, config);
  for (int k = 0; k < 6; ++k) {
    ASSERT_TRUE(g.applyMutation(CppnMutation::kAddNeuron, db, rng, config));
  }
  int added = 0;
  for (int k = 0; k < 200; ++k) {
    const std::size_t before = g.links().size();
    if (g.applyMutation(CppnMutation::kAddLink, db, rng, config)) {
      ++added;
      ASSERT_EQ(g.links().size(), before + 1);
      const CppnLinkGene& l = g.links().back();
      EXPECT_LE(CppnGenome::splitDepth(l.from, db), CppnGenome::splitDepth(l.to, db));
      EXPECT_NE(g.findNode(l.from)->kind, CppnNodeKind::kOutput);
    }
  }
  EXPECT_GT(added, 10);
  // Depths: inputs 0, outputs 1, a split of input -> output at 1/2, of input -> that node at 1/4.
  EXPECT_EQ(CppnGenome::splitDepth(1, db), 0.0);
  EXPECT_EQ(CppnGenome::splitDepth(7, db), 1.0);
  InnovationDatabase fresh;
  const std::uint32_t mid = fresh.splitNode(1, 7, [](std::uint32_t) { return false; });
  const std::uint32_t quarter = fresh.splitNode(1, mid, [](std::uint32_t) { return false; });
  EXPECT_EQ(CppnGenome::splitDepth(mid, fresh), 0.5);
  EXPECT_EQ(CppnGenome::splitDepth(quarter, fresh), 0.25);
}

TEST(CppnMultiNeat, ActivationChangeNeverTouchesOutputsAndAlwaysChangesTheFunction) {
  const CppnConfig config;
  InnovationDatabase db;
  Rng rng(18);
  CppnGenome g = CppnGenome::minimal(db, config);
  // Only outputs: always a failure.
  for (int k = 0; k < 50; ++k) {
    EXPECT_FALSE(g.applyMutation(CppnMutation::kActivation, db, rng, config));
  }
  ASSERT_TRUE(g.applyMutation(CppnMutation::kAddNeuron, db, rng, config));
  int changed = 0;
  for (int k = 0; k < 200; ++k) {
    const CppnGenome before = g;
    if (g.applyMutation(CppnMutation::kActivation, db, rng, config)) {
      ++changed;
      EXPECT_NE(g, before);
    } else {
      EXPECT_EQ(g, before);
    }
  }
  // One hidden node among 6 non-inputs, and 4 of 5 draws differ: 200 x 1/6 x 4/5 = 27 expected.
  EXPECT_GT(changed, 10);
  EXPECT_LT(changed, 50);
}

TEST(CppnMultiNeat, MutationsKeepEveryGenomeWithinTheConstraints) {
  CppnConfig config;
  config.add_neuron_prob = 0.3;
  config.add_link_prob = 0.3;
  config.remove_link_prob = 0.3;
  InnovationDatabase db;
  Rng rng(19);
  for (int genome = 0; genome < 30; ++genome) {
    CppnGenome g = CppnGenome::random(db, rng, config);
    for (int k = 0; k < 40; ++k) {
      ASSERT_TRUE(g.mutate(db, rng, config));
      ASSERT_FALSE(g.failsConstraints());
      ASSERT_NO_THROW(CppnGenome::fromRecord(g.toRecord()));
    }
  }
}
