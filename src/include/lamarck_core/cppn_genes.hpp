// The genes of the CPPN body genotype (lamarck_core/cppn_genome.hpp): node and link genes,
// the fixed nodes, the activations, and the flat record of a genome.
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
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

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

}  // namespace lamarck
