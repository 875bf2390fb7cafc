// A CPPN genome compiled for evaluation.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "lamarck_core/cppn_genes.hpp"

namespace lamarck {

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

}  // namespace lamarck
