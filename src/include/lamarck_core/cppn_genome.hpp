// The body genotype: a NEAT-style CPPN (compositional pattern-producing network).
//
// A genome is a list of node genes and a list of link genes. Links carry innovation numbers
// that an InnovationDatabase (one per run) hands out, so that the same structural change made in
// two genomes gets the same number and crossover can align genes by it. The network is always a
// DAG (no recurrent links, no self-loops): every mutation keeps it so, fromRecord() rejects
// anything else, and evaluation runs in topological order.
//
// Fixed nodes (the same in every genome):
//   inputs  0 constant 1, 1 x, 2 y, 3 z, 4 chain length         (node ids 0..4)
//   outputs 5 empty, 6 brick, 7 hinge, 8 rotation 0, 9 rotation 90 (node ids 5..9, tanh)
// Hidden nodes get ids from 10 on. One of the inputs has the kind kBias: the one MultiNEAT's
// structural rules treat as its bias (cppn.bias_input). MultiNEAT takes its last input for the
// bias, and the original code fed [1, x, y, z, chain length], so there the chain length is the
// "bias": links from it are never split and do not count as a hidden node's input.
//
// Every node has an activation and a slope A: tanh(A x), signed step (x > 0), 2 exp(-A x^2) - 1,
// sin(A x), or linear x (MultiNEAT's signed functions). A hidden node draws A uniformly in
// [cppn.min_activation_slope, cppn.max_activation_slope] when it is made, outputs take the
// middle of that range.
//
// Link genes are kept in the genome's own order, the order in which they were made (MultiNEAT's:
// the weight mutation's "tail" and remove-link depend on it), not sorted by innovation.
//
// Mutation (cppn.mutation_operator) chooses one operator by a roulette wheel over {add neuron,
// add link, remove link, mutate weights, change activation, mutate slopes} with the config's
// weights, and draws again until an operator succeeds. Two operator sets:
//   - multineat: MultiNEAT 0.10's Genome::MutateWithConstraints as the original code called
//     it, with its quirks: a "severe" weight mutation (cppn.severe_mutation_prob) computes new
//     weights, never stores them and reports success; links at index >= max(0.8 N, 25) are
//     redrawn on every weight mutation; remove-link picks index floor(U (N - 1)) (never the newest
//     link) and, when 127 tries all leave a dead end, leaves the genome unchanged but reports
//     success; add-neuron deletes the link it splits; add-link draws a source among all nodes
//     and a target among the non-inputs, 32 times at most, and refuses a link that runs against
//     MultiNEAT's split depth (inputs 0, outputs 1, a hidden node the mean of the link it split);
//     change-activation draws among the non-input nodes and fails on an output or on the same
//     function; a result with a dead-end hidden node (no input but from the bias, or no output),
//     no links, or a cycle is thrown away and the whole mutation made again.
//   - uniform: each operator always changes the genome when it succeeds, choosing uniformly
//     among the valid candidates (add-link: every new pair that keeps the graph acyclic; remove-
//     link: every link whose removal strands no hidden node; add-neuron disables the link it
//     splits, as classic NEAT does).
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
constexpr int kNumInputs = 5;  ///< including the constant 1
constexpr int kNumOutputs = 5;
constexpr int kNumActivations = 5;
/// Input indices (= node ids).
constexpr int kInputConstant = 0;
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
/// The links of the minimal genome (every input to every output): MultiNEAT's
/// m_initial_num_links, the start of the weight mutation's tail.
constexpr int kInitialLinks = kNumInputs * kNumOutputs;
/// MultiNEAT's share of the links before the weight mutation's tail.
constexpr double kWeightTailStart = 0.8;
/// MultiNEAT's default NeuronTries and LinkTries (add neuron, add link), and the tries its
/// remove-link makes before it gives up (the original code sets none of them).
constexpr int kNeuronTries = 64;
constexpr int kLinkTries = 32;
constexpr int kRemoveLinkTries = 128;
/// Roulette draws (and, for multineat, whole mutations thrown away) in mutate() before it gives
/// up (only reachable when every operator with a positive probability is impossible).
constexpr int kMaxMutationAttempts = 1000;
}  // namespace cppn

using CppnInputs = std::array<double, cppn::kNumInputs>;
using CppnOutputs = std::array<double, cppn::kNumOutputs>;

/// The inputs for one query: the constant 1, the cell and the chain length.
CppnInputs cppnInputs(double x, double y, double z, double chain_length);

/// The activation with slope A (see the file comment).
double applyActivation(CppnActivation activation, double slope, double x);
std::string activationName(CppnActivation activation);

struct CppnNodeGene {
  std::uint32_t id = 0;
  CppnNodeKind kind = CppnNodeKind::kHidden;
  CppnActivation activation = CppnActivation::kTanh;
  double slope = 1.0;  ///< A (not used for inputs)
  bool operator==(const CppnNodeGene& o) const {
    return id == o.id && kind == o.kind && activation == o.activation && slope == o.slope;
  }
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
  std::vector<double> node_slopes;             ///< empty: every slope 1 (bags made before slopes)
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
  /// The link (from, to) whose split made hidden node `node`, if a split made it.
  std::optional<std::pair<std::uint32_t, std::uint32_t>> splitOrigin(std::uint32_t node) const;

  std::uint32_t nextInnovation() const { return next_innovation_; }
  std::uint32_t nextNodeId() const { return next_node_id_; }

  InnovationRecord toRecord() const;
  /// Throws std::invalid_argument naming the problem.
  static InnovationDatabase fromRecord(const InnovationRecord& record);

 private:
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> links_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> splits_;
  std::map<std::uint32_t, std::pair<std::uint32_t, std::uint32_t>> origins_;  ///< node -> split link
  std::uint32_t next_innovation_ = 0;
  std::uint32_t next_node_id_ = cppn::kFirstHiddenId;
};

enum class CppnMutation { kAddNeuron, kAddLink, kRemoveLink, kWeights, kActivation, kSlopes };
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
    double slope;
    std::vector<std::pair<std::size_t, double>> incoming;  ///< (value index, weight), in genome order
  };
  std::size_t node_count_ = 0;
  std::vector<Step> steps_;  ///< every non-input node, in topological order
  std::array<std::size_t, cppn::kNumOutputs> outputs_{};
};

class CppnGenome {
 public:
  /// The starting structure: every input linked to every output with weight 0, as MultiNEAT's
  /// Genome(..., FS_NEAT = false, seed type 0) builds it; the bias input and the outputs' slope
  /// from `config`.
  static CppnGenome minimal(InnovationDatabase& innovations, const CppnConfig& config = CppnConfig{});
  /// minimal() followed by config.initial_mutations calls of mutate().
  static CppnGenome random(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);

  /// One mutation by config.mutation_operator (see the file comment); returns the operator that
  /// succeeded (with multineat a success may leave the genome unchanged), or nothing if none
  /// could succeed within cppn::kMaxMutationAttempts draws.
  std::optional<CppnMutation> mutate(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);
  /// One operator of config.mutation_operator's set; false when it fails (uniform: the genome
  /// is then unchanged).
  bool applyMutation(CppnMutation mutation, InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);

  /// MultiNEAT's constraints on a mutated genome: a hidden node without an input from a
  /// non-bias node or without an output, no links at all, or a cycle.
  bool failsConstraints() const;

  /// The split depth MultiNEAT orders nodes by (SplitY): inputs 0, outputs 1, a hidden node the
  /// mean of the two ends of the link whose split made it.
  static double splitDepth(std::uint32_t id, const InnovationDatabase& innovations);

  /// The input MultiNEAT treats as the bias (node 0 or node 4).
  std::uint32_t biasId() const;

  /// Aligns link genes by innovation number: a matching gene comes whole (weight and enabled
  /// flag) from either parent at random, disjoint and excess genes from the fitter parent. The
  /// child has the fitter parent's nodes; a node both parents hold takes its activation from
  /// either at random. Throws std::invalid_argument if the parents disagree on what an
  /// innovation number means (genomes of different runs).
  static CppnGenome crossover(const CppnGenome& a, const CppnGenome& b, bool a_is_fitter, Rng& rng);

  CppnOutputs evaluate(const CppnInputs& inputs) const;
  CppnNetwork network() const { return CppnNetwork(*this); }

  /// Nodes sorted by id, links in the genome's order (the order they were made in).
  const std::vector<CppnNodeGene>& nodes() const { return nodes_; }
  const std::vector<CppnLinkGene>& links() const { return links_; }
  const CppnNodeGene* findNode(std::uint32_t id) const;
  const CppnLinkGene* findLink(std::uint32_t innovation) const;
  bool hasNode(std::uint32_t id) const { return findNode(id) != nullptr; }
  int hiddenCount() const;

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
  void insertNode(const CppnNodeGene& node);
  CppnNodeGene newHiddenNode(std::uint32_t id, CppnActivation activation, Rng& rng, const CppnConfig& config) const;

  // The uniform operators.
  bool addLinkUniform(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);
  bool removeLinkUniform(Rng& rng);
  bool addNeuronUniform(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);
  bool changeActivationUniform(Rng& rng);
  // MultiNEAT's operators (Genome::Mutate_* of MultiNEAT 0.10).
  bool addLinkMultiNeat(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);
  bool removeLinkMultiNeat(Rng& rng);
  bool addNeuronMultiNeat(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config);
  bool changeActivationMultiNeat(Rng& rng);
  bool mutateWeights(Rng& rng, const CppnConfig& config);
  bool mutateSlopes(Rng& rng, const CppnConfig& config);

  std::vector<CppnNodeGene> nodes_;
  std::vector<CppnLinkGene> links_;
};

}  // namespace lamarck
