// The CPG network of a body: one oscillator per hinge, coupled to the hinges within tree
// distance 2 (eq. 1 of the paper), integrated with classical RK4 at the control rate.
//
// Weight vector layout (what Evaluate and the brain genotype exchange):
//   1. the internal weights w_i of the hinges, in hinge (breadth-first) order;
//   2. the coupling weights w_ab, over the couplings in the order (i, j), i < j, of the
//      oscillator indices.
// Hinges that share a 2D cell (a body that rises into z) read the same genotype entries. With
// cpg.stacked_hinges = separate (the original code) each still has its own entry of the vector,
// so learning can give them different weights, and writing back keeps the last one; with
// shared, every distinct genotype location is one entry (in order of first appearance), so
// stacked hinges share their weights. Without stacking both give [w_0 .. w_{n-1}, w_(0,1) ...].
#pragma once

#include <array>
#include <string>
#include <vector>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"

namespace lamarck {

/// Where a CPG weight lives in the brain genotype: a 2D cell and one of its 14 slots.
/// Slot 0 is the hinge's own weight; 1..13 are the relative positions of kNeighbourOffsets.
struct BrainSlotKey {
  int x = 0;
  int y = 0;
  int slot = 0;
  bool operator==(const BrainSlotKey& o) const { return x == o.x && y == o.y && slot == o.slot; }
};

/// Relative (dx, dy) of slots 1..13 of a cell (index 0 here is slot 1).
constexpr std::array<std::array<int, 2>, 13> kNeighbourOffsets{
    {{1, 0}, {1, 1}, {0, 1}, {-1, 0}, {-1, -1}, {0, -1}, {-1, 1}, {1, -1}, {2, 0}, {0, 2}, {-2, 0}, {0, -2}, {0, 0}}};

/// Slot (1..13) of a relative offset, or -1 when it is not within L1 distance 2.
int neighbourSlot(int dx, int dy);

/// A coupling between oscillators a and b: dx_a/dt += w x_b and dx_b/dt -= w x_a.
/// a is the hinge whose 2D cell has the larger genotype index (larger y, then larger x);
/// for hinges in one cell, the earlier one.
struct CpgCoupling {
  int a = 0;
  int b = 0;
};

class CpgLayout {
 public:
  /// Couples every pair of hinges within neighbour_distance in the body tree.
  static CpgLayout fromBody(const Body& body, int neighbour_distance, StackedHinges stacked = StackedHinges::kSeparate);
  /// The same, with cpg's neighbour distance and stacked_hinges.
  static CpgLayout fromBody(const Body& body, const CpgConfig& cpg) {
    return fromBody(body, cpg.neighbour_distance, cpg.stacked_hinges);
  }

  int oscillatorCount() const { return static_cast<int>(oscillator_params_.size()); }
  const std::vector<CpgCoupling>& couplings() const { return couplings_; }
  /// Length of the weight vector.
  int parameterCount() const { return static_cast<int>(keys_.size()); }
  /// Weight vector index of each oscillator's internal weight.
  const std::vector<int>& oscillatorParameters() const { return oscillator_params_; }
  /// Weight vector index of each coupling's weight.
  const std::vector<int>& couplingParameters() const { return coupling_params_; }
  /// Genotype location of each weight vector entry.
  const std::vector<BrainSlotKey>& parameterKeys() const { return keys_; }

 private:
  /// The entry of `key`: a new one, or with `shared` the one it already has.
  int parameterFor(const BrainSlotKey& key, bool shared);

  std::vector<int> oscillator_params_;
  std::vector<CpgCoupling> couplings_;
  std::vector<int> coupling_params_;
  std::vector<BrainSlotKey> keys_;
};

/// The oscillator network dX/dt = W X with X = (x_0..x_{n-1}, y_0..y_{n-1}).
class CpgNetwork {
 public:
  /// Throws std::invalid_argument when weights has the wrong length or a non-finite value.
  CpgNetwork(const CpgLayout& layout, const std::vector<double>& weights, double initial_state);

  /// One classical 4-stage RK4 step of length dt.
  void step(double dt);
  void reset(double initial_state);

  int size() const { return n_; }
  double x(int i) const { return state_[static_cast<std::size_t>(i)]; }
  double y(int i) const { return state_[static_cast<std::size_t>(n_ + i)]; }

 private:
  void derivative(const std::vector<double>& s, std::vector<double>& ds) const;

  int n_ = 0;
  std::vector<double> internal_;  // w_i per oscillator
  struct Coupling {
    int a;
    int b;
    double w;
  };
  std::vector<Coupling> couplings_;
  std::vector<double> state_, k1_, k2_, k3_, k4_, tmp_;
};

/// Checks a weight vector against a layout; returns an empty string when it is fine.
std::string checkWeights(const CpgLayout& layout, const std::vector<double>& weights);

}  // namespace lamarck
