#include "lamarck_core/cppn_genome.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cppn_graph.hpp"

namespace lamarck {

namespace {

[[noreturn]] void rejectGenome(const std::string& what) { throw std::invalid_argument("invalid CPPN genome: " + what); }

/// The kind a node must have in a genome whose bias is node `bias`.
CppnNodeKind expectedKind(std::uint32_t id, std::uint32_t bias) {
  if (id == bias) {
    return CppnNodeKind::kBias;
  }
  if (id < static_cast<std::uint32_t>(cppn::kNumInputs)) {
    return CppnNodeKind::kInput;
  }
  if (id < cppn::kFirstHiddenId) {
    return CppnNodeKind::kOutput;
  }
  return CppnNodeKind::kHidden;
}

std::uint32_t biasNodeOf(CppnBiasInput bias) {
  return static_cast<std::uint32_t>(bias == CppnBiasInput::kChainLength ? cppn::kInputChainLength
                                                                        : cppn::kInputConstant);
}

CppnActivation expectedFixedActivation(CppnNodeKind kind) {
  return kind == CppnNodeKind::kOutput ? CppnActivation::kTanh : CppnActivation::kLinear;
}

std::string kindName(CppnNodeKind kind) {
  switch (kind) {
    case CppnNodeKind::kInput:
      return "input";
    case CppnNodeKind::kBias:
      return "bias";
    case CppnNodeKind::kOutput:
      return "output";
    case CppnNodeKind::kHidden:
      return "hidden";
  }
  return "unknown";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// CppnGenome: construction and access

CppnGenome CppnGenome::minimal(InnovationDatabase& innovations, const CppnConfig& config) {
  CppnGenome g;
  const std::uint32_t bias = biasNodeOf(config.bias_input);
  // MultiNEAT gives the outputs the middle of the slope range.
  const double output_slope = 0.5 * (config.min_activation_slope + config.max_activation_slope);
  for (std::uint32_t id = 0; id < cppn::kFirstHiddenId; ++id) {
    const CppnNodeKind kind = expectedKind(id, bias);
    g.nodes_.push_back(
        CppnNodeGene{id, kind, expectedFixedActivation(kind), kind == CppnNodeKind::kOutput ? output_slope : 1.0});
  }
  for (int o = 0; o < cppn::kNumOutputs; ++o) {
    for (int i = 0; i < cppn::kNumInputs; ++i) {
      const auto from = static_cast<std::uint32_t>(i);
      const std::uint32_t to = outputId(o);
      g.links_.push_back(CppnLinkGene{innovations.linkInnovation(from, to), from, to, 0.0, true});
    }
  }
  return g;
}

CppnGenome CppnGenome::random(InnovationDatabase& innovations, Rng& rng, const CppnConfig& config) {
  CppnGenome g = minimal(innovations, config);
  for (int k = 0; k < config.initial_mutations; ++k) {
    g.mutate(innovations, rng, config);
  }
  return g;
}

const CppnNodeGene* CppnGenome::findNode(std::uint32_t id) const {
  const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), id,
                                   [](const CppnNodeGene& n, std::uint32_t v) { return n.id < v; });
  return it != nodes_.end() && it->id == id ? &*it : nullptr;
}

const CppnLinkGene* CppnGenome::findLink(std::uint32_t innovation) const {
  const auto it = std::find_if(links_.begin(), links_.end(),
                               [innovation](const CppnLinkGene& l) { return l.innovation == innovation; });
  return it != links_.end() ? &*it : nullptr;
}

std::uint32_t CppnGenome::biasId() const {
  const CppnNodeGene* last = findNode(static_cast<std::uint32_t>(cppn::kInputChainLength));
  return last != nullptr && last->kind == CppnNodeKind::kBias ? last->id
                                                              : static_cast<std::uint32_t>(cppn::kInputConstant);
}

int CppnGenome::hiddenCount() const {
  return static_cast<int>(std::count_if(nodes_.begin(), nodes_.end(),
                                        [](const CppnNodeGene& n) { return n.kind == CppnNodeKind::kHidden; }));
}

void CppnGenome::insertNode(const CppnNodeGene& node) {
  const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), node.id,
                                   [](const CppnNodeGene& n, std::uint32_t v) { return n.id < v; });
  nodes_.insert(it, node);
}

CppnOutputs CppnGenome::evaluate(const CppnInputs& inputs) const { return CppnNetwork(*this).evaluate(inputs); }

// ---------------------------------------------------------------------------------------------
// Crossover

CppnGenome CppnGenome::crossover(const CppnGenome& a, const CppnGenome& b, bool a_is_fitter, Rng& rng) {
  const CppnGenome& fit = a_is_fitter ? a : b;
  const CppnGenome& other = a_is_fitter ? b : a;
  CppnGenome child;
  child.nodes_.reserve(fit.nodes_.size());
  for (const CppnNodeGene& n : fit.nodes_) {
    const CppnNodeGene* m = other.findNode(n.id);
    if (m != nullptr && m->kind != n.kind) {
      rejectGenome("crossover parents disagree on node " + std::to_string(n.id) + " (" + kindName(n.kind) + " and " +
                   kindName(m->kind) + "): genomes of different runs?");
    }
    child.nodes_.push_back(m != nullptr && rng.bernoulli(0.5) ? *m : n);
  }
  // Every child link is one of the fitter parent's innovations, so the child has its topology
  // (a DAG whose nodes all exist) and only weights, enabled flags and activations mix.
  child.links_.reserve(fit.links_.size());
  for (const CppnLinkGene& l : fit.links_) {
    const CppnLinkGene* m = other.findLink(l.innovation);
    if (m != nullptr && (m->from != l.from || m->to != l.to)) {
      rejectGenome("crossover parents disagree on innovation " + std::to_string(l.innovation) + " (" +
                   std::to_string(l.from) + " -> " + std::to_string(l.to) + " and " + std::to_string(m->from) + " -> " +
                   std::to_string(m->to) + "): genomes of different runs?");
    }
    child.links_.push_back(m != nullptr && rng.bernoulli(0.5) ? *m : l);
  }
  return child;
}

// ---------------------------------------------------------------------------------------------
// Records

CppnGenomeRecord CppnGenome::toRecord() const {
  CppnGenomeRecord r;
  for (const CppnNodeGene& n : nodes_) {
    r.node_ids.push_back(n.id);
    r.node_kinds.push_back(static_cast<std::uint8_t>(n.kind));
    r.node_activations.push_back(static_cast<std::uint8_t>(n.activation));
    r.node_slopes.push_back(n.slope);
  }
  for (const CppnLinkGene& l : links_) {
    r.link_innovations.push_back(l.innovation);
    r.link_from.push_back(l.from);
    r.link_to.push_back(l.to);
    r.link_weights.push_back(l.weight);
    r.link_enabled.push_back(l.enabled ? 1U : 0U);
  }
  return r;
}

CppnGenome CppnGenome::fromRecord(const CppnGenomeRecord& r) {
  const std::size_t n_nodes = r.node_ids.size();
  if (r.node_kinds.size() != n_nodes || r.node_activations.size() != n_nodes) {
    std::ostringstream out;
    out << "node arrays differ in length (node_ids " << n_nodes << ", node_kinds " << r.node_kinds.size()
        << ", node_activations " << r.node_activations.size() << ")";
    rejectGenome(out.str());
  }
  if (!r.node_slopes.empty() && r.node_slopes.size() != n_nodes) {
    rejectGenome("node_slopes has " + std::to_string(r.node_slopes.size()) + " entries for " + std::to_string(n_nodes) +
                 " nodes (it may be empty: every slope 1)");
  }
  // The bias is node 4 (the chain length, MultiNEAT's last input) if that node says so, else 0.
  std::uint32_t bias = static_cast<std::uint32_t>(cppn::kInputConstant);
  for (std::size_t i = 0; i < n_nodes; ++i) {
    if (r.node_ids[i] == static_cast<std::uint32_t>(cppn::kInputChainLength) &&
        r.node_kinds[i] == static_cast<std::uint8_t>(CppnNodeKind::kBias)) {
      bias = r.node_ids[i];
    }
  }
  const std::size_t n_links = r.link_innovations.size();
  if (r.link_from.size() != n_links || r.link_to.size() != n_links || r.link_weights.size() != n_links ||
      r.link_enabled.size() != n_links) {
    std::ostringstream out;
    out << "link arrays differ in length (link_innovations " << n_links << ", link_from " << r.link_from.size()
        << ", link_to " << r.link_to.size() << ", link_weights " << r.link_weights.size() << ", link_enabled "
        << r.link_enabled.size() << ")";
    rejectGenome(out.str());
  }
  CppnGenome g;
  std::set<std::uint32_t> ids;
  for (std::size_t i = 0; i < n_nodes; ++i) {
    const std::uint32_t id = r.node_ids[i];
    const std::string where = "node " + std::to_string(i) + " (id " + std::to_string(id) + ")";
    if (r.node_kinds[i] > static_cast<std::uint8_t>(CppnNodeKind::kHidden)) {
      rejectGenome(where + " has unknown kind " + std::to_string(r.node_kinds[i]) +
                   " (known: 0 input, 1 bias, 2 output, 3 hidden)");
    }
    if (r.node_activations[i] >= static_cast<std::uint8_t>(cppn::kNumActivations)) {
      rejectGenome(where + " has unknown activation " + std::to_string(r.node_activations[i]) +
                   " (known: 0 tanh, 1 signed step, 2 signed gauss, 3 signed sine, 4 linear)");
    }
    const auto kind = static_cast<CppnNodeKind>(r.node_kinds[i]);
    const auto activation = static_cast<CppnActivation>(r.node_activations[i]);
    if (!ids.insert(id).second) {
      rejectGenome("duplicate node id " + std::to_string(id));
    }
    const CppnNodeKind expected = expectedKind(id, bias);
    if (kind != expected) {
      rejectGenome(where + " is " + kindName(kind) + ", but id " + std::to_string(id) + " must be " +
                   kindName(expected) + " (ids 0..4 inputs, one of 0 and 4 the bias, 5..9 outputs, 10.. hidden)");
    }
    const double slope = r.node_slopes.empty() ? 1.0 : r.node_slopes[i];
    if (!std::isfinite(slope)) {
      rejectGenome(where + " has a non-finite slope");
    }
    if (kind != CppnNodeKind::kHidden && activation != expectedFixedActivation(kind)) {
      rejectGenome(where + " (" + kindName(kind) + ") has activation " + activationName(activation) + ", not " +
                   activationName(expectedFixedActivation(kind)));
    }
    g.nodes_.push_back(CppnNodeGene{id, kind, activation, slope});
  }
  for (std::uint32_t id = 0; id < cppn::kFirstHiddenId; ++id) {
    if (ids.count(id) == 0) {
      rejectGenome("fixed node " + std::to_string(id) + " (" + kindName(expectedKind(id, bias)) + ") is missing");
    }
  }
  std::sort(g.nodes_.begin(), g.nodes_.end(), [](const CppnNodeGene& x, const CppnNodeGene& y) { return x.id < y.id; });

  std::set<std::uint32_t> innovations;
  std::set<std::pair<std::uint32_t, std::uint32_t>> connections;
  for (std::size_t i = 0; i < n_links; ++i) {
    const std::uint32_t from = r.link_from[i];
    const std::uint32_t to = r.link_to[i];
    const std::string where = "link " + std::to_string(i) + " (innovation " + std::to_string(r.link_innovations[i]) +
                              ", " + std::to_string(from) + " -> " + std::to_string(to) + ")";
    if (!innovations.insert(r.link_innovations[i]).second) {
      rejectGenome("duplicate link innovation " + std::to_string(r.link_innovations[i]));
    }
    const CppnNodeGene* source = g.findNode(from);
    const CppnNodeGene* target = g.findNode(to);
    if (source == nullptr) {
      rejectGenome(where + " is dangling: node " + std::to_string(from) + " does not exist");
    }
    if (target == nullptr) {
      rejectGenome(where + " is dangling: node " + std::to_string(to) + " does not exist");
    }
    if (from == to) {
      rejectGenome(where + " is a self-loop (no recurrent links allowed)");
    }
    if (isSource(target->kind)) {
      rejectGenome(where + " leads into " + kindName(target->kind) + " node " + std::to_string(to));
    }
    if (source->kind == CppnNodeKind::kOutput) {
      rejectGenome(where + " leaves output node " + std::to_string(from) + " (outputs are sinks)");
    }
    if (!connections.insert(std::make_pair(from, to)).second) {
      rejectGenome(where + " duplicates another link between the same nodes");
    }
    if (!std::isfinite(r.link_weights[i])) {
      rejectGenome(where + " has a non-finite weight");
    }
    if (r.link_enabled[i] > 1U) {
      rejectGenome(where + " has enabled flag " + std::to_string(r.link_enabled[i]) + " (must be 0 or 1)");
    }
    g.links_.push_back(CppnLinkGene{r.link_innovations[i], from, to, r.link_weights[i], r.link_enabled[i] == 1U});
  }
  // The links keep the record's order: the genome's own (see the file comment of the header).

  // Recurrence over all link genes (a disabled gene may be enabled again through crossover).
  const std::vector<std::size_t> cycle = findCycle(linkChildren(g.nodes_, g.links_));
  if (!cycle.empty()) {
    std::ostringstream msg;
    msg << "links form a cycle (no recurrence allowed):";
    for (std::size_t k = 0; k < cycle.size(); ++k) {
      msg << (k == 0 ? " " : " -> ") << g.nodes_[cycle[k]].id;
    }
    rejectGenome(msg.str());
  }
  return g;
}

}  // namespace lamarck
