// The brain genotype: a fixed array of CPG weights over the 2D body grid, and its reversible
// mapping to and from the CPG weight vector of one body (the paper's "Brain Genotype" section).
//
// Layout. The grid has G x G cells (G = BrainConfig::grid_size, odd), 2D coordinates
// x, y in -(G-1)/2 .. (G-1)/2, the core at (0, 0). Every cell holds 14 weights:
//   slot 0      the internal weight w_i of a hinge at that cell,
//   slots 1..13 the coupling to the cell at the relative offset kNeighbourOffsets[slot - 1]
//               (the 12 cells within L1 distance 2, and slot 13 = (0, 0): the other hinge at
//               the same 2D cell, when the body rises into z).
// The cell index of (x, y) is the paper's
//     index = x + G*y + (G*G)/2      (integer division),
// which runs over 0 .. G*G-1 with the centre at (G*G)/2; it is also the array row. The centre
// (the core's own cell) is used only by a hinge straight above or below the core, which the
// original code builds and reads from its array's core cell as well; the paper's count of
// G*G - 1 cells (440 for G = 21) leaves that cell out. The flat value array is row-major: the
// weight of (row, slot) is values()[row * 14 + slot], G*G*14 values (441 x 14 for G = 21).
//
// Which cell and slot a CPG weight lives at is decided by CpgLayout (cpg.hpp): a coupling sits at
// the cell with the larger index, at the slot of the other cell's relative position. read() and
// writeBack() use exactly CpgLayout::parameterKeys(), so writeBack(layout, w) followed by
// read(layout) returns w bit for bit and touches no other gene: Lamarckian inheritance. (With
// cpg.stacked_hinges = separate two entries may share a location; the later one is written last
// and wins, as in the original code.)
//
// Only odd G is accepted: for even G the index formula does not describe a square grid centred on
// the core (a centred grid has no middle cell, and the formula would alias cells of its edges).
#pragma once

#include <vector>

#include "lamarck_core/config.hpp"
#include "lamarck_core/cpg.hpp"
#include "lamarck_core/random.hpp"

namespace lamarck {

class BrainGenotype {
 public:
  /// Weights per cell: 1 internal weight, 12 couplings within L1 distance 2, 1 same-cell coupling.
  static constexpr int kSlotsPerCell = 14;

  /// All genes zero. Throws std::invalid_argument unless grid_size is odd and at least 3.
  explicit BrainGenotype(int grid_size);
  /// From a flat row-major array (e.g. read back from a bag). Throws std::invalid_argument when
  /// the size is not G*G * 14 or a value is not finite.
  BrainGenotype(int grid_size, std::vector<double> values);

  /// Every gene drawn from N(0, init_sigma), in flat order.
  static BrainGenotype random(const BrainConfig& config, Rng& rng);

  /// Gaussian mutation: each gene, with probability mutation_probability, gets
  /// N(0, mutation_sigma) added. Genes are visited in flat order; a Bernoulli draw for every gene,
  /// followed by a normal draw only for the genes that mutate. The config's grid size must match.
  void mutate(const BrainConfig& config, Rng& rng);

  /// The CPG weight vector of a body (what the simulator takes): entry p is the gene at
  /// layout.parameterKeys()[p]. Throws std::out_of_range when a key's cell is outside the grid.
  std::vector<double> read(const CpgLayout& layout) const;

  /// Writes each entry of weights, in order, to exactly the cell and slot read() takes it from
  /// (entries sharing a location: the last one stays); no other gene
  /// changes. Throws std::invalid_argument when weights has the wrong length or a non-finite value
  /// and std::out_of_range as read() does; in either case nothing is written.
  void writeBack(const CpgLayout& layout, const std::vector<double>& weights);

  int gridSize() const { return grid_size_; }
  /// Number of rows: G*G.
  int cellCount() const { return grid_size_ * grid_size_; }
  /// Largest |x| and |y| of a cell: (G - 1) / 2.
  int halfExtent() const { return grid_size_ / 2; }

  /// The paper's cell index x + G*y + (G*G)/2. Throws std::out_of_range outside the grid.
  int cellIndex(int x, int y) const;
  /// Array row of a cell: its index (see the header comment). Throws as cellIndex does.
  int rowOf(int x, int y) const;
  /// Index into values() of a genotype location. Throws std::out_of_range as rowOf does, and for
  /// a slot outside 0..13.
  std::size_t flatIndex(const BrainSlotKey& key) const;

  double at(const BrainSlotKey& key) const { return values_[flatIndex(key)]; }
  double at(int row, int slot) const;

  /// All genes, row-major, kSlotsPerCell per row.
  const std::vector<double>& values() const { return values_; }

  bool operator==(const BrainGenotype& other) const {
    return grid_size_ == other.grid_size_ && values_ == other.values_;
  }
  bool operator!=(const BrainGenotype& other) const { return !(*this == other); }

 private:
  int grid_size_ = 0;
  std::vector<double> values_;
};

}  // namespace lamarck
