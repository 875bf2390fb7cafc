#include "lamarck_core/cpg.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lamarck {

namespace {

/// Genotype order of 2D cells: index = x + G*y + G*G/2 grows with y, then with x.
bool cellAfter(int ax, int ay, int bx, int by) { return ay > by || (ay == by && ax > bx); }

}  // namespace

int neighbourSlot(int dx, int dy) {
  for (std::size_t i = 0; i < kNeighbourOffsets.size(); ++i) {
    if (kNeighbourOffsets[i][0] == dx && kNeighbourOffsets[i][1] == dy) {
      return static_cast<int>(i) + 1;
    }
  }
  return -1;
}

int CpgLayout::parameterFor(const BrainSlotKey& key, bool shared) {
  for (std::size_t i = 0; shared && i < keys_.size(); ++i) {
    if (keys_[i] == key) {
      return static_cast<int>(i);
    }
  }
  keys_.push_back(key);
  return static_cast<int>(keys_.size()) - 1;
}

CpgLayout CpgLayout::fromBody(const Body& body, int neighbour_distance, StackedHinges stacked) {
  CpgLayout layout;
  const bool shared = stacked == StackedHinges::kShared;
  const std::vector<int>& hinges = body.hinges();
  for (int h : hinges) {
    const GridPosition& g = body.module(h).grid;
    layout.oscillator_params_.push_back(layout.parameterFor(BrainSlotKey{g[0], g[1], 0}, shared));
  }
  const int n = static_cast<int>(hinges.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const int hi = hinges[static_cast<std::size_t>(i)];
      const int hj = hinges[static_cast<std::size_t>(j)];
      if (body.treeDistance(hi, hj) > neighbour_distance) {
        continue;
      }
      const GridPosition& gi = body.module(hi).grid;
      const GridPosition& gj = body.module(hj).grid;
      CpgCoupling c{i, j};
      if (cellAfter(gj[0], gj[1], gi[0], gi[1])) {
        c = CpgCoupling{j, i};
      }
      const GridPosition& anchor = c.a == i ? gi : gj;
      const GridPosition& other = c.a == i ? gj : gi;
      const int s = neighbourSlot(other[0] - anchor[0], other[1] - anchor[1]);
      if (s < 0) {
        std::ostringstream out;
        out << "hinges " << hi << " and " << hj << " are neighbours in the tree but not within L1 distance 2 "
            << "on the grid; the brain genotype has no slot for their coupling";
        throw std::invalid_argument(out.str());
      }
      layout.couplings_.push_back(c);
      layout.coupling_params_.push_back(layout.parameterFor(BrainSlotKey{anchor[0], anchor[1], s}, shared));
    }
  }
  return layout;
}

std::string checkWeights(const CpgLayout& layout, const std::vector<double>& weights) {
  if (static_cast<int>(weights.size()) != layout.parameterCount()) {
    std::ostringstream out;
    out << "weight vector has " << weights.size() << " values but this body's CPG needs " << layout.parameterCount()
        << " (" << layout.oscillatorCount() << " oscillators, " << layout.couplings().size() << " couplings)";
    return out.str();
  }
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!std::isfinite(weights[i])) {
      std::ostringstream out;
      out << "weight " << i << " is not finite (" << weights[i] << ")";
      return out.str();
    }
  }
  return {};
}

CpgNetwork::CpgNetwork(const CpgLayout& layout, const std::vector<double>& weights, double initial_state)
    : n_(layout.oscillatorCount()) {
  const std::string problem = checkWeights(layout, weights);
  if (!problem.empty()) {
    throw std::invalid_argument(problem);
  }
  for (int p : layout.oscillatorParameters()) {
    internal_.push_back(weights[static_cast<std::size_t>(p)]);
  }
  for (std::size_t c = 0; c < layout.couplings().size(); ++c) {
    const CpgCoupling& cp = layout.couplings()[c];
    couplings_.push_back(Coupling{cp.a, cp.b, weights[static_cast<std::size_t>(layout.couplingParameters()[c])]});
  }
  const auto size = 2 * static_cast<std::size_t>(n_);
  for (auto* v : {&state_, &k1_, &k2_, &k3_, &k4_, &tmp_}) {
    v->assign(size, 0.0);
  }
  reset(initial_state);
}

void CpgNetwork::reset(double initial_state) { state_.assign(state_.size(), initial_state); }

void CpgNetwork::derivative(const std::vector<double>& s, std::vector<double>& ds) const {
  for (int i = 0; i < n_; ++i) {
    const auto xi = static_cast<std::size_t>(i);
    const auto yi = static_cast<std::size_t>(n_) + xi;
    ds[xi] = internal_[xi] * s[yi];
    ds[yi] = -internal_[xi] * s[xi];
  }
  for (const Coupling& c : couplings_) {
    const auto a = static_cast<std::size_t>(c.a);
    const auto b = static_cast<std::size_t>(c.b);
    ds[a] += c.w * s[b];
    ds[b] -= c.w * s[a];
  }
}

void CpgNetwork::step(double dt) {
  const std::size_t m = state_.size();
  derivative(state_, k1_);
  for (std::size_t i = 0; i < m; ++i) {
    tmp_[i] = state_[i] + 0.5 * dt * k1_[i];
  }
  derivative(tmp_, k2_);
  for (std::size_t i = 0; i < m; ++i) {
    tmp_[i] = state_[i] + 0.5 * dt * k2_[i];
  }
  derivative(tmp_, k3_);
  for (std::size_t i = 0; i < m; ++i) {
    tmp_[i] = state_[i] + dt * k3_[i];
  }
  derivative(tmp_, k4_);
  for (std::size_t i = 0; i < m; ++i) {
    state_[i] += dt / 6.0 * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
  }
}

}  // namespace lamarck
