// A CPPN genome compiled for evaluation (CppnNetwork), and the activations of its nodes.
#include "lamarck_core/cppn_network.hpp"

#include <cmath>
#include <map>

#include "cppn_graph.hpp"
#include "lamarck_core/cppn_genome.hpp"

namespace lamarck {

CppnInputs cppnInputs(double x, double y, double z, double chain_length) {
  CppnInputs in{};
  in[cppn::kInputConstant] = 1.0;
  in[cppn::kInputX] = x;
  in[cppn::kInputY] = y;
  in[cppn::kInputZ] = z;
  in[cppn::kInputChainLength] = chain_length;
  return in;
}

double applyActivation(CppnActivation activation, double slope, double x) {
  switch (activation) {
    case CppnActivation::kTanh:
      return std::tanh(slope * x);
    case CppnActivation::kSignedStep:
      return x > 0.0 ? 1.0 : -1.0;
    case CppnActivation::kSignedGauss:
      return 2.0 * std::exp(-slope * x * x) - 1.0;
    case CppnActivation::kSignedSine:
      return std::sin(slope * x);
    case CppnActivation::kLinear:
      return x;
  }
  return x;
}

std::string activationName(CppnActivation activation) {
  switch (activation) {
    case CppnActivation::kTanh:
      return "tanh";
    case CppnActivation::kSignedStep:
      return "signed step";
    case CppnActivation::kSignedGauss:
      return "signed gauss";
    case CppnActivation::kSignedSine:
      return "signed sine";
    case CppnActivation::kLinear:
      return "linear";
  }
  return "unknown";
}
CppnNetwork::CppnNetwork(const CppnGenome& genome) {
  const auto& nodes = genome.nodes();
  node_count_ = nodes.size();
  std::map<std::uint32_t, std::size_t> index;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    index[nodes[i].id] = i;
  }
  std::vector<std::vector<std::pair<std::size_t, double>>> incoming(nodes.size());
  std::vector<std::vector<std::size_t>> outgoing(nodes.size());
  for (const CppnLinkGene& link : genome.links()) {  // genome order: a fixed summation order
    if (!link.enabled) {
      continue;
    }
    const std::size_t from = index.at(link.from);
    const std::size_t to = index.at(link.to);
    incoming[to].emplace_back(from, link.weight);
    outgoing[from].push_back(to);
  }
  for (std::size_t i : topologicalOrder(outgoing)) {
    if (!isSource(nodes[i].kind)) {
      steps_.push_back(Step{i, nodes[i].activation, nodes[i].slope, std::move(incoming[i])});
    }
  }
  for (int o = 0; o < cppn::kNumOutputs; ++o) {
    outputs_[static_cast<std::size_t>(o)] = index.at(outputId(o));
  }
}

CppnOutputs CppnNetwork::evaluate(const CppnInputs& inputs) const {
  std::vector<double> value(node_count_, 0.0);
  // Nodes are sorted by id, and the inputs are ids 0..kNumInputs-1.
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    value[i] = inputs[i];
  }
  for (const Step& step : steps_) {
    double sum = 0.0;
    for (const auto& [from, weight] : step.incoming) {
      sum += weight * value[from];
    }
    value[step.node] = applyActivation(step.activation, step.slope, sum);
  }
  CppnOutputs out{};
  for (std::size_t o = 0; o < out.size(); ++o) {
    out[o] = value[outputs_[o]];
  }
  return out;
}

}  // namespace lamarck
