// Stand-ins for simulation in the tests of the evolution loop: deterministic in the weights, so
// runs compare bit for bit.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "lamarck_core/evolution.hpp"

namespace lamarck_test {

/// The fitness a stand-in simulation gives weights.
inline double fakeFitness(const std::vector<double>& weights) {
  double score = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    score += std::sin(weights[i] * static_cast<double>(i + 1));
  }
  return weights.empty() ? 0.0 : score / static_cast<double>(weights.size());
}

/// setLearned, and for a newborn with an inheritance twin the stand-in fitness of its twin.
inline void learnWithTwin(lamarck::Evolution& evolution, std::uint32_t id, const lamarck::LearningResult& result) {
  evolution.setLearned(id, result);
  if (evolution.individual(id).hasTwin()) {
    evolution.setTwinFitness(id, fakeFitness(evolution.individual(id).twin));
  }
}

}  // namespace lamarck_test
