// The body genotype: a NEAT-style CPPN (compositional pattern-producing network).
//
// A genome is a list of node genes and a list of link genes. Links carry innovation numbers
// that an InnovationDatabase (one per run) hands out, so that the same structural change made in
// two genomes gets the same number and crossover can align genes by it. The network is always a
// DAG (no recurrent links, no self-loops): every mutation keeps it so, fromRecord() rejects
// anything else, and evaluation runs in topological order.
//
// The genes are in cppn_genes.hpp, the innovation numbers in innovation_database.hpp and the
// compiled network in cppn_network.hpp.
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

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lamarck_core/config.hpp"
#include "lamarck_core/cppn_genes.hpp"
#include "lamarck_core/cppn_network.hpp"
#include "lamarck_core/innovation_database.hpp"
#include "lamarck_core/random.hpp"

namespace lamarck {

enum class CppnMutation { kAddNeuron, kAddLink, kRemoveLink, kWeights, kActivation, kSlopes };
std::string mutationName(CppnMutation mutation);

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
