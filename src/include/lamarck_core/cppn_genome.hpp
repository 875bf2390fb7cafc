// The body genotype: a NEAT-style CPPN (compositional pattern-producing network).
//
// A genome is a list of node genes and a list of link genes. Links carry innovation numbers
// that an InnovationDatabase (one per run) hands out, so that the same structural change made in
// two genomes gets the same number and crossover can align genes by it. The network is always a
// DAG (no recurrent links, no self-loops): every mutation keeps it so, fromRecord() rejects
// anything else, and evaluation runs in topological order.
//
// Fixed nodes (the same in every genome):
//   inputs  0 bias (=1), 1 x, 2 y, 3 z, 4 chain length      (node ids 0..4)
//   outputs 5 empty, 6 brick, 7 hinge, 8 rotation 0, 9 rotation 90 (node ids 5..9, tanh)
// Hidden nodes get ids from 10 on.
//
// Mutation follows MultiNEAT (the library the paper's code used) with these interpretations:
//   - mutate() applies exactly one operator, chosen by a roulette wheel over
//     {add neuron, add link, remove link, mutate weights, change activation} with the weights
//     add_neuron_prob, add_link_prob, remove_link_prob, mutate_weights_prob,
//     mutate_activation_prob, and draws again until an operator succeeds (MultiNEAT
//     Genome::Mutate, which the paper's code called through MutateWithConstraints).
//   - overall_mutation_rate is, as in MultiNEAT's Species::Reproduce, the probability that a
//     child made by crossover is also mutated (mutateAfterCrossover); a clone is always mutated.
//     The paper's code never went through that path (it mutated every offspring), so whether to
//     use it is the evolver's choice.
//   - add link: a new link between two nodes not yet linked (in either direction), from an
//     input, the bias or a hidden node to a hidden or output node, that keeps the graph acyclic;
//     chosen uniformly among all such pairs; weight uniform in +-weight_replacement_max_power.
//   - remove link: removes one link gene, chosen uniformly among those whose removal leaves at
//     least one link and leaves every hidden node with an incoming and an outgoing link
//     (MultiNEAT retries until no hidden node is a dead end).
//   - add neuron: splits an enabled link that does not come from the bias (MultiNEAT does not
//     split bias links): the link is disabled (classic NEAT; MultiNEAT deletes it), a hidden
//     node with an activation drawn equally likely from the five functions is added, the link
//     into it gets weight 1 and the link out of it the old weight.
//   - mutate weights: every link gene is, with probability kWeightReplacementRate (MultiNEAT's
//     default WeightReplacementRate), replaced by a uniform draw in
//     +-weight_replacement_max_power, else perturbed by a uniform draw in
//     +-weight_mutation_max_power; then clamped to +-max_weight. Left out of MultiNEAT: its
//     "severe" variant (which computes a new weight but never stores it) and its rule that the
//     newest 20% of the links beyond the initial ones are always replaced.
//   - change activation: a random hidden node gets one of the other four activation functions
//     (outputs keep tanh, MutateOutputActivationFunction = false in the paper's code).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lamarck_core/config.hpp"
#include "lamarck_core/random.hpp"

namespace lamarck {

enum class CppnNodeKind : std::uint8_t { kInput = 0, kBias = 1, kOutput = 2, kHidden = 3 };

enum class CppnActivation : std::uint8_t {
  kTanh = 0,
  kSignedStep = 1,   ///< +1 for x > 0, else -1
  kSignedGauss = 2,  ///< 2 exp(-x^2) - 1
  kSignedSine = 3,   ///< sin(x)
  kLinear = 4,       ///< x (also stored for input nodes, whose activation is not used)
};

namespace cppn {
constexpr int kNumInputs = 5;  ///< including the bias
constexpr int kNumOutputs = 5;
constexpr int kNumActivations = 5;
/// Input indices (= node ids).
constexpr int kInputBias = 0;
constexpr int kInputX = 1;
constexpr int kInputY = 2;
constexpr int kInputZ = 3;
constexpr int kInputChainLength = 4;
/// Output indices (node id = kNumInputs + index).
constexpr int kOutputEmpty = 0;
constexpr int kOutputBrick = 1;
constexpr int kOutputHinge = 2;
constexpr int kOutputRotation0 = 3;
constexpr int kOutputRotation90 = 4;
/// First id of a hidden node.
constexpr std::uint32_t kFirstHiddenId = kNumInputs + kNumOutputs;
/// MultiNEAT's default WeightReplacementRate (not among the paper's settings, so not in
/// CppnConfig): the share of links a weight mutation replaces instead of perturbing.
constexpr double kWeightReplacementRate = 0.2;
/// Roulette draws in mutate() before it gives up (only reachable when every operator with a
/// positive probability is impossible, e.g. all probabilities zero).
constexpr int kMaxMutationAttempts = 1000;
}  // namespace cppn

using CppnInputs = std::array<double, cppn::kNumInputs>;
using CppnOutputs = std::array<double, cppn::kNumOutputs>;

/// The inputs for one query: bias 1, the cell and the chain length.
CppnInputs cppnInputs(double x, double y, double z, double chain_length);

double applyActivation(CppnActivation activation, double x);
std::string activationName(CppnActivation activation);

struct CppnNodeGene {
  std::uint32_t id = 0;
  CppnNodeKind kind = CppnNodeKind::kHidden;
  CppnActivation activation = CppnActivation::kTanh;
  bool operator==(const CppnNodeGene& o) const { return id == o.id && kind == o.kind && activation == o.activation; }
};

struct CppnLinkGene {
  std::uint32_t innovation = 0;
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  double weight = 0.0;
  bool enabled = true;
  bool operator==(const CppnLinkGene& o) const {
    return innovation == o.innovation && from == o.from && to == o.to && weight == o.weight && enabled == o.enabled;
  }
};

/// A genome as flat arrays, field for field the ROS message lamarck_msgs/CppnGenome (a ROS
/// bool[] is a std::vector<uint8_t> in roscpp, hence link_enabled).
struct CppnGenomeRecord {
  std::vector<std::uint32_t> node_ids;
  std::vector<std::uint8_t> node_kinds;        ///< CppnNodeKind
  std::vector<std::uint8_t> node_activations;  ///< CppnActivation
  std::vector<std::uint32_t> link_innovations;
  std::vector<std::uint32_t> link_from;
  std::vector<std::uint32_t> link_to;
  std::vector<double> link_weights;
  std::vector<std::uint8_t> link_enabled;  ///< 0 or 1
};

/// The state of an InnovationDatabase as flat arrays, for saving a run and resuming it.
struct InnovationRecord {
  std::vector<std::uint32_t> link_innovations;
  std::vector<std::uint32_t> link_from;
  std::vector<std::uint32_t> link_to;
  std::vector<std::uint32_t> split_from;  ///< split k made node split_node[k] on link
  std::vector<std::uint32_t> split_to;    ///< (split_from[k], split_to[k])
  std::vector<std::uint32_t> split_node;
  std::uint32_t next_innovation = 0;
  std::uint32_t next_node_id = cppn::kFirstHiddenId;
};

/// Innovation numbers and hidden-node ids of one run. Not thread-safe: mutate genomes one after
/// another in a fixed order, so that a run's numbers do not depend on scheduling.
class InnovationDatabase {
 public:
  InnovationDatabase() = default;

  /// The innovation number of link (from, to): the one given before, or a new one.
  std::uint32_t linkInnovation(std::uint32_t from, std::uint32_t to);

  /// The id of the hidden node made by splitting link (from, to): the first id made before by
  /// such a split that the genome does not hold yet (has_node), else a new one.
  std::uint32_t splitNode(std::uint32_t from, std::uint32_t to, const std::function<bool(std::uint32_t)>& has_node);

  /// The innovation of link (from, to) if it was ever given.
  std::optional<std::uint32_t> findLink(std::uint32_t from, std::uint32_t to) const;

  std::uint32_t nextInnovation() const { return next_innovation_; }
  std::uint32_t nextNodeId() const { return next_node_id_; }

  InnovationRecord toRecord() const;
  /// Throws std::invalid_argument naming the problem.
  static InnovationDatabase fromRecord(const InnovationRecord& record);

 private:
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> links_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> splits_;
  std::uint32_t next_innovation_ = 0;
  std::uint32_t next_node_id_ = cppn::kFirstHiddenId;
};

enum class CppnMutation { kAddNeuron, kAddLink, kRemoveLink, kWeights, kActivation };
std::string mutationName(CppnMutation mutation);

class CppnGenome;

/// A genome compiled for evaluation: the enabled links of each node in topological order.
class CppnNetwork {
 public:
  explicit CppnNetwork(const CppnGenome& genome);
  CppnOutputs evaluate(const CppnInputs& inputs) const;

 private:
  struct Step {
    std::size_t node;  ///< index into the value array
    CppnActivation activation;
    std::vector<std::pair<std::size_t, double>> incoming;  ///< (value index, weight), by innovation
  };
  std::size_t node_count_ = 0;
  std::vector<Step> steps_;  ///< every non-input node, in topological order
  std::array<std::size_t, cppn::kNumOutputs> outputs_{};
};

class CppnGenome {
 public:
  /// The starting structure: every input (bias included) linked to every output with weight 0,
  /// as MultiNEAT's Genome(..., FS_NEAT = false, seed type 0) builds it.
  static CppnGenome minimal(InnovationDatabase& innovations);
  /// minimal() followed by config.initial_mutations calls of mutate().
  static CppnGenome random(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);

  /// One mutation chosen by roulette wheel (see the file comment); returns which one was made,
  /// or nothing if no operator could succeed within cppn::kMaxMutationAttempts draws.
  std::optional<CppnMutation> mutate(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);
  /// With probability config.overall_mutation_rate, mutate() (MultiNEAT's rule for a mated child).
  std::optional<CppnMutation> mutateAfterCrossover(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);
  /// One operator; false (and the genome unchanged) when it is impossible.
  bool applyMutation(CppnMutation mutation, InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);

  bool mutateAddLink(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);
  bool mutateRemoveLink(Rng& rng);
  bool mutateAddNeuron(InnovationDatabase& innovations, Rng& rng);
  bool mutateWeights(Rng& rng, const CppnConfig& config);
  bool mutateActivation(Rng& rng);

  /// Aligns link genes by innovation number: a matching gene comes whole (weight and enabled
  /// flag) from either parent at random, disjoint and excess genes from the fitter parent. The
  /// child has the fitter parent's nodes; a node both parents hold takes its activation from
  /// either at random. Throws std::invalid_argument if the parents disagree on what an
  /// innovation number means (genomes of different runs).
  static CppnGenome crossover(const CppnGenome& a, const CppnGenome& b, bool a_is_fitter, Rng& rng);

  CppnOutputs evaluate(const CppnInputs& inputs) const;
  CppnNetwork network() const { return CppnNetwork(*this); }

  /// Nodes sorted by id, links sorted by innovation number.
  const std::vector<CppnNodeGene>& nodes() const { return nodes_; }
  const std::vector<CppnLinkGene>& links() const { return links_; }
  const CppnNodeGene* findNode(std::uint32_t id) const;
  const CppnLinkGene* findLink(std::uint32_t innovation) const;
  bool hasNode(std::uint32_t id) const { return findNode(id) != nullptr; }
  int hiddenCount() const;
  int enabledLinkCount() const;

  CppnGenomeRecord toRecord() const;
  /// Validates and builds a genome; throws std::invalid_argument naming the first problem
  /// (array lengths, unknown kinds or activations, missing or wrong fixed nodes, duplicate ids
  /// or innovations, dangling links, links into inputs or out of outputs, self-loops, cycles,
  /// non-finite weights, enabled flags other than 0 and 1).
  static CppnGenome fromRecord(const CppnGenomeRecord& record);

  bool operator==(const CppnGenome& o) const { return nodes_ == o.nodes_ && links_ == o.links_; }
  bool operator!=(const CppnGenome& o) const { return !(*this == o); }

 private:
  CppnGenome() = default;
  void insertLink(const CppnLinkGene& link);
  void insertNode(const CppnNodeGene& node);

  std::vector<CppnNodeGene> nodes_;
  std::vector<CppnLinkGene> links_;
};

}  // namespace lamarck
