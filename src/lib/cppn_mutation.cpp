// Mutation of the body genome: the roulette wheel and the two operator sets of
// cppn.mutation_operator (cppn_genome.hpp explains both).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "cppn_graph.hpp"
#include "lamarck_core/cppn_genome.hpp"

namespace lamarck {

namespace {

CppnActivation randomActivation(Rng& rng) {
  return static_cast<CppnActivation>(rng.below(static_cast<std::uint64_t>(cppn::kNumActivations)));
}

}  // namespace

std::string mutationName(CppnMutation mutation) {
  switch (mutation) {
    case CppnMutation::kAddNeuron:
      return "add neuron";
    case CppnMutation::kAddLink:
      return "add link";
    case CppnMutation::kRemoveLink:
      return "remove link";
    case CppnMutation::kWeights:
      return "mutate weights";
    case CppnMutation::kActivation:
      return "change activation";
    case CppnMutation::kSlopes:
      return "mutate slopes";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------------------
// The roulette wheel

std::optional<CppnMutation> CppnGenome::mutate(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config) {
  // The order of the wheel is part of the random stream; keep it fixed.
  const std::array<std::pair<CppnMutation, double>, 6> wheel{{
      {CppnMutation::kAddNeuron, config.add_neuron_prob},
      {CppnMutation::kAddLink, config.add_link_prob},
      {CppnMutation::kRemoveLink, config.remove_link_prob},
      {CppnMutation::kWeights, config.mutate_weights_prob},
      {CppnMutation::kActivation, config.mutate_activation_prob},
      {CppnMutation::kSlopes, config.mutate_slope_prob},
  }};
  double total = 0.0;
  for (const auto& entry : wheel) {
    total += std::max(0.0, entry.second);
  }
  if (!(total > 0.0)) {
    return std::nullopt;
  }
  const auto spin = [&wheel, total, &rng] {
    double r = rng.uniform(0.0, total);
    CppnMutation chosen = wheel.front().first;
    for (const auto& entry : wheel) {
      const double p = std::max(0.0, entry.second);
      if (p > 0.0) {
        chosen = entry.first;  // the last positive entry also catches rounding at the top end
        if (r < p) {
          break;
        }
      }
      r -= p;
    }
    return chosen;
  };
  const bool multineat = config.mutation_operator == CppnMutationOperator::kMultiNeat;
  // multineat: MutateWithConstraints makes the whole mutation again on a fresh copy until the
  // result passes the constraints; uniform operators never break them.
  int draws = 0;
  while (draws < cppn::kMaxMutationAttempts) {
    CppnGenome child = *this;
    std::optional<CppnMutation> made;
    while (!made && draws < cppn::kMaxMutationAttempts) {
      ++draws;
      const CppnMutation chosen = spin();
      if (child.applyMutation(chosen, innovations, rng, config)) {
        made = chosen;
      }
    }
    if (made && (!multineat || !child.failsConstraints())) {
      *this = std::move(child);
      return made;
    }
  }
  return std::nullopt;
}

bool CppnGenome::applyMutation(CppnMutation mutation, InnovationDatabase& innovations, Rng& rng,
                               const CppnConfig& config) {
  const bool multineat = config.mutation_operator == CppnMutationOperator::kMultiNeat;
  switch (mutation) {
    case CppnMutation::kAddNeuron:
      return multineat ? addNeuronMultiNeat(innovations, rng, config) : addNeuronUniform(innovations, rng, config);
    case CppnMutation::kAddLink:
      return multineat ? addLinkMultiNeat(innovations, rng, config) : addLinkUniform(innovations, rng, config);
    case CppnMutation::kRemoveLink:
      return multineat ? removeLinkMultiNeat(rng) : removeLinkUniform(rng);
    case CppnMutation::kWeights:
      return mutateWeights(rng, config);
    case CppnMutation::kActivation:
      return multineat ? changeActivationMultiNeat(rng) : changeActivationUniform(rng);
    case CppnMutation::kSlopes:
      return mutateSlopes(rng, config);
  }
  return false;
}

bool CppnGenome::failsConstraints() const {
  if (links_.empty()) {
    return true;
  }
  std::set<std::uint32_t> fed;    // hidden nodes with an input from a non-bias node
  std::set<std::uint32_t> feeds;  // nodes with an output
  for (const CppnLinkGene& l : links_) {
    if (findNode(l.from)->kind != CppnNodeKind::kBias) {
      fed.insert(l.to);
    }
    feeds.insert(l.from);
  }
  for (const CppnNodeGene& n : nodes_) {
    if (n.kind == CppnNodeKind::kHidden && (fed.count(n.id) == 0 || feeds.count(n.id) == 0)) {
      return true;
    }
  }
  return topologicalOrder(linkChildren(nodes_, links_)).size() != nodes_.size();
}

double CppnGenome::splitDepth(std::uint32_t id, const InnovationDatabase& innovations) {
  if (id < static_cast<std::uint32_t>(cppn::kNumInputs)) {
    return 0.0;
  }
  if (id < cppn::kFirstHiddenId) {
    return 1.0;
  }
  const auto origin = innovations.splitOrigin(id);
  if (!origin) {
    return 0.5;  // a hidden node no split made (a hand-made genome): between inputs and outputs
  }
  // The ends of the split link are older than the node, so the recursion ends.
  return 0.5 * (splitDepth(origin->first, innovations) + splitDepth(origin->second, innovations));
}

CppnNodeGene CppnGenome::newHiddenNode(std::uint32_t id, CppnActivation activation, Rng& rng,
                                       const CppnConfig& config) const {
  // MultiNEAT draws A uniformly in [MinActivationA, MaxActivationA] for every new hidden node.
  const double slope = rng.uniform(config.min_activation_slope, config.max_activation_slope);
  return CppnNodeGene{id, CppnNodeKind::kHidden, activation, slope};
}

// ---------------------------------------------------------------------------------------------
// Operators shared by both sets

bool CppnGenome::mutateWeights(Rng& rng, const CppnConfig& config) {
  if (links_.empty()) {
    return false;
  }
  const bool multineat = config.mutation_operator == CppnMutationOperator::kMultiNeat;
  if (multineat && rng.bernoulli(config.severe_mutation_prob)) {
    // MultiNEAT 0.10's severe mutation draws a new weight for every link into a local variable
    // and never stores it, yet reports success: the genome leaves unchanged.
    return true;
  }
  // MultiNEAT's tail: with more links than the minimal genome, those at index >=
  // max(floor(0.8 N), 25) are always redrawn instead of perturbed.
  std::size_t tail = links_.size();
  if (multineat) {
    const auto initial = static_cast<std::size_t>(cppn::kInitialLinks);
    tail = links_.size() > initial
               ? static_cast<std::size_t>(static_cast<double>(links_.size()) * cppn::kWeightTailStart)
               : 0;
    tail = std::max(tail, initial);
  }
  for (std::size_t i = 0; i < links_.size(); ++i) {
    double w = links_[i].weight;
    if (i >= tail || rng.bernoulli(config.weight_replacement_rate)) {
      w = rng.uniform(-config.weight_replacement_max_power, config.weight_replacement_max_power);
    } else {
      w += rng.uniform(-config.weight_mutation_max_power, config.weight_mutation_max_power);
    }
    links_[i].weight = std::clamp(w, -config.max_weight, config.max_weight);
  }
  return true;
}

bool CppnGenome::mutateSlopes(Rng& rng, const CppnConfig& config) {
  bool any = false;
  for (CppnNodeGene& n : nodes_) {
    if (n.kind != CppnNodeKind::kHidden) {
      continue;  // outputs keep theirs (MutateOutputActivationFunction is false in the original)
    }
    n.slope += rng.uniform(-config.slope_mutation_max_power, config.slope_mutation_max_power);
    n.slope = std::clamp(n.slope, config.min_activation_slope, config.max_activation_slope);
    any = true;
  }
  // MultiNEAT reports success even without a hidden node.
  return any || config.mutation_operator == CppnMutationOperator::kMultiNeat;
}

// ---------------------------------------------------------------------------------------------
// The uniform operators

bool CppnGenome::addLinkUniform(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config) {
  // reach[i][j]: a path of link genes leads from node i to node j (indices into nodes_). A new
  // link i -> j keeps the graph acyclic exactly when j does not reach i.
  const std::size_t n = nodes_.size();
  const auto indexOf = [this](std::uint32_t id) { return static_cast<std::size_t>(findNode(id) - nodes_.data()); };
  std::vector<std::vector<std::size_t>> children(n);
  std::vector<std::vector<bool>> linked(n, std::vector<bool>(n, false));
  for (const CppnLinkGene& l : links_) {
    const std::size_t from = indexOf(l.from);
    const std::size_t to = indexOf(l.to);
    children[from].push_back(to);
    linked[from][to] = true;
  }
  const std::vector<std::size_t> order = topologicalOrder(children);
  std::vector<std::vector<bool>> reach(n, std::vector<bool>(n, false));
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    for (std::size_t c : children[*it]) {
      reach[*it][c] = true;
      for (std::size_t j = 0; j < n; ++j) {
        if (reach[c][j]) {
          reach[*it][j] = true;
        }
      }
    }
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> candidates;
  for (std::size_t i = 0; i < n; ++i) {
    if (nodes_[i].kind == CppnNodeKind::kOutput) {
      continue;
    }
    for (std::size_t j = 0; j < n; ++j) {
      // reach[j][i] also covers an existing gene j -> i, which would make a 2-cycle.
      if (i == j || isSource(nodes_[j].kind) || linked[i][j] || reach[j][i]) {
        continue;
      }
      candidates.emplace_back(nodes_[i].id, nodes_[j].id);
    }
  }
  if (candidates.empty()) {
    return false;
  }
  const auto [from, to] = candidates[rng.below(candidates.size())];
  const double weight = rng.uniform(-config.weight_replacement_max_power, config.weight_replacement_max_power);
  links_.push_back(CppnLinkGene{innovations.linkInnovation(from, to), from, to,
                                std::clamp(weight, -config.max_weight, config.max_weight), true});
  return true;
}

bool CppnGenome::removeLinkUniform(Rng& rng) {
  if (links_.size() < 2) {
    return false;
  }
  std::map<std::uint32_t, int> in_count;
  std::map<std::uint32_t, int> out_count;
  for (const CppnLinkGene& l : links_) {
    ++out_count[l.from];
    ++in_count[l.to];
  }
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const CppnLinkGene& l = links_[i];
    const bool strands_from = findNode(l.from)->kind == CppnNodeKind::kHidden && out_count[l.from] == 1;
    const bool strands_to = findNode(l.to)->kind == CppnNodeKind::kHidden && in_count[l.to] == 1;
    if (!strands_from && !strands_to) {
      candidates.push_back(i);
    }
  }
  if (candidates.empty()) {
    return false;
  }
  links_.erase(links_.begin() + static_cast<std::ptrdiff_t>(candidates[rng.below(candidates.size())]));
  return true;
}

bool CppnGenome::addNeuronUniform(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config) {
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].enabled && findNode(links_[i].from)->kind != CppnNodeKind::kBias) {
      candidates.push_back(i);
    }
  }
  if (candidates.empty()) {
    return false;
  }
  CppnLinkGene& split = links_[candidates[rng.below(candidates.size())]];
  split.enabled = false;
  const std::uint32_t from = split.from;
  const std::uint32_t to = split.to;
  const double weight = split.weight;  // copied: push_back below invalidates `split`
  const std::uint32_t node = innovations.splitNode(from, to, [this](std::uint32_t id) { return hasNode(id); });
  const CppnActivation activation = randomActivation(rng);
  insertNode(newHiddenNode(node, activation, rng, config));
  const std::uint32_t in_innovation = innovations.linkInnovation(from, node);
  const std::uint32_t out_innovation = innovations.linkInnovation(node, to);
  links_.push_back(CppnLinkGene{in_innovation, from, node, 1.0, true});
  links_.push_back(CppnLinkGene{out_innovation, node, to, weight, true});
  return true;
}

bool CppnGenome::changeActivationUniform(Rng& rng) {
  std::vector<std::size_t> hidden;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].kind == CppnNodeKind::kHidden) {
      hidden.push_back(i);
    }
  }
  if (hidden.empty()) {
    return false;
  }
  CppnNodeGene& node = nodes_[hidden[rng.below(hidden.size())]];
  // One of the other activations, equally likely.
  const auto offset = 1U + rng.below(static_cast<std::uint64_t>(cppn::kNumActivations - 1));
  node.activation = static_cast<CppnActivation>((static_cast<std::uint64_t>(node.activation) + offset) %
                                                static_cast<std::uint64_t>(cppn::kNumActivations));
  return true;
}

// ---------------------------------------------------------------------------------------------
// MultiNEAT's operators

bool CppnGenome::addLinkMultiNeat(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config) {
  // Genome::Mutate_AddLink with RecurrentProb 0 and MutateAddLinkFromBiasProb 0: a source among
  // all nodes, a target among the non-inputs, drawn again (LinkTries times at most) while the
  // link runs against the split depth, exists already, leaves an output or is a self-link.
  std::vector<std::size_t> targets;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (!isSource(nodes_[i].kind)) {
      targets.push_back(i);
    }
  }
  std::map<std::uint32_t, double> depth;
  for (const CppnNodeGene& n : nodes_) {
    depth[n.id] = splitDepth(n.id, innovations);
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> linked;
  for (const CppnLinkGene& l : links_) {
    linked.emplace(l.from, l.to);
  }
  for (int attempt = 0; attempt < cppn::kLinkTries - 1; ++attempt) {  // the tries'th draw gives up
    const CppnNodeGene& from = nodes_[rng.below(nodes_.size())];
    const CppnNodeGene& to = nodes_[targets[rng.below(targets.size())]];
    if (depth[from.id] > depth[to.id] || linked.count({from.id, to.id}) != 0 || from.kind == CppnNodeKind::kOutput ||
        from.id == to.id) {
      continue;
    }
    const double weight = rng.uniform(-config.weight_replacement_max_power, config.weight_replacement_max_power);
    links_.push_back(CppnLinkGene{innovations.linkInnovation(from.id, to.id), from.id, to.id, weight, true});
    return true;
  }
  return false;
}

bool CppnGenome::removeLinkMultiNeat(Rng& rng) {
  // Genome::Mutate's REMOVE_LINK case around Mutate_RemoveLink: remove the link at index
  // floor(U (N - 1)) of a fresh copy until the result keeps a link and has no dead end; after
  // kRemoveLinkTries - 1 tries it gives up with the genome unchanged, reporting the last try.
  if (links_.size() < 2) {
    return false;
  }
  for (int attempt = 0; attempt < cppn::kRemoveLinkTries - 1; ++attempt) {
    CppnGenome trial = *this;
    const auto index = static_cast<std::size_t>(rng.uniform() * static_cast<double>(links_.size() - 1));
    trial.links_.erase(trial.links_.begin() + static_cast<std::ptrdiff_t>(index));
    if (!trial.links_.empty() && !trial.failsConstraints()) {
      *this = std::move(trial);
      return true;
    }
  }
  return true;
}

bool CppnGenome::addNeuronMultiNeat(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config) {
  // Genome::Mutate_AddNeuron: a link drawn among all of them, again (NeuronTries times at most)
  // while it comes from the bias; the link is deleted and replaced by two through the new node.
  if (links_.empty()) {
    return false;
  }
  const std::uint32_t bias = biasId();
  std::optional<std::size_t> chosen;
  for (int attempt = 0; attempt < cppn::kNeuronTries && !chosen; ++attempt) {
    const std::size_t i = links_.size() == 1 ? 0 : rng.below(links_.size());
    if (links_[i].from != bias) {
      chosen = i;
    } else if (links_.size() == 1) {
      return false;
    }
  }
  if (!chosen) {
    return false;
  }
  const CppnLinkGene split = links_[*chosen];
  links_.erase(links_.begin() + static_cast<std::ptrdiff_t>(*chosen));
  const std::uint32_t node =
      innovations.splitNode(split.from, split.to, [this](std::uint32_t id) { return hasNode(id); });
  // MultiNEAT draws the slope before the activation.
  const double slope = rng.uniform(config.min_activation_slope, config.max_activation_slope);
  const CppnActivation activation = randomActivation(rng);
  insertNode(CppnNodeGene{node, CppnNodeKind::kHidden, activation, slope});
  links_.push_back(CppnLinkGene{innovations.linkInnovation(split.from, node), split.from, node, 1.0, true});
  links_.push_back(CppnLinkGene{innovations.linkInnovation(node, split.to), node, split.to, split.weight, true});
  return true;
}

bool CppnGenome::changeActivationMultiNeat(Rng& rng) {
  // Genome::Mutate_NeuronActivation_Type: a node among the non-inputs; an output, or the same
  // function drawn again, is a failure.
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (!isSource(nodes_[i].kind)) {
      candidates.push_back(i);
    }
  }
  CppnNodeGene& node = nodes_[candidates[rng.below(candidates.size())]];
  if (node.kind == CppnNodeKind::kOutput) {
    return false;
  }
  const CppnActivation drawn = randomActivation(rng);
  if (drawn == node.activation) {
    return false;
  }
  node.activation = drawn;
  return true;
}

}  // namespace lamarck
