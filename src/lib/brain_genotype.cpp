#include "lamarck_core/brain_genotype.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace lamarck {

namespace {

int checkedGridSize(int grid_size) {
  if (grid_size < 3 || grid_size % 2 == 0) {
    std::ostringstream out;
    out << "brain genotype: grid size " << grid_size
        << " is not allowed (it must be odd and at least 3, so that the core sits at the centre cell)";
    throw std::invalid_argument(out.str());
  }
  return grid_size;
}

std::size_t geneCount(int grid_size) {
  return static_cast<std::size_t>(grid_size * grid_size) * static_cast<std::size_t>(BrainGenotype::kSlotsPerCell);
}

void checkSigma(const char* name, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    std::ostringstream out;
    out << "brain config: " << name << " is " << value << " (must be finite and not negative)";
    throw std::invalid_argument(out.str());
  }
}

}  // namespace

BrainGenotype::BrainGenotype(int grid_size)
    : grid_size_(checkedGridSize(grid_size)), values_(geneCount(grid_size), 0.0) {}

BrainGenotype::BrainGenotype(int grid_size, std::vector<double> values)
    : grid_size_(checkedGridSize(grid_size)), values_(std::move(values)) {
  if (values_.size() != geneCount(grid_size_)) {
    std::ostringstream out;
    out << "brain genotype: " << values_.size() << " values given, but a " << grid_size_ << " x " << grid_size_
        << " grid needs " << cellCount() << " cells x " << kSlotsPerCell << " = " << geneCount(grid_size_);
    throw std::invalid_argument(out.str());
  }
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (!std::isfinite(values_[i])) {
      std::ostringstream out;
      out << "brain genotype: value " << i << " (row " << i / kSlotsPerCell << ", slot " << i % kSlotsPerCell
          << ") is not finite (" << values_[i] << ")";
      throw std::invalid_argument(out.str());
    }
  }
}

BrainGenotype BrainGenotype::random(const BrainConfig& config, Rng& rng) {
  checkSigma("init_sigma", config.init_sigma);
  BrainGenotype genotype(config.grid_size);
  for (double& gene : genotype.values_) {
    gene = rng.normal(0.0, config.init_sigma);
  }
  return genotype;
}

void BrainGenotype::mutate(const BrainConfig& config, Rng& rng) {
  if (config.grid_size != grid_size_) {
    std::ostringstream out;
    out << "brain genotype: cannot mutate a " << grid_size_ << " x " << grid_size_ << " genotype with a config for a "
        << config.grid_size << " x " << config.grid_size << " grid";
    throw std::invalid_argument(out.str());
  }
  if (!(config.mutation_probability >= 0.0 && config.mutation_probability <= 1.0)) {
    std::ostringstream out;
    out << "brain config: mutation_probability is " << config.mutation_probability << " (must be in [0, 1])";
    throw std::invalid_argument(out.str());
  }
  checkSigma("mutation_sigma", config.mutation_sigma);
  for (double& gene : values_) {
    if (rng.bernoulli(config.mutation_probability)) {
      gene += rng.normal(0.0, config.mutation_sigma);
    }
  }
}

int BrainGenotype::cellIndex(int x, int y) const {
  const int h = halfExtent();
  if (x < -h || x > h || y < -h || y > h) {
    std::ostringstream out;
    out << "brain genotype: cell (" << x << ", " << y << ") is outside the " << grid_size_ << " x " << grid_size_
        << " grid (coordinates " << -h << " .. " << h << ")";
    throw std::out_of_range(out.str());
  }
  return x + grid_size_ * y + (grid_size_ * grid_size_) / 2;
}

int BrainGenotype::rowOf(int x, int y) const { return cellIndex(x, y); }

std::size_t BrainGenotype::flatIndex(const BrainSlotKey& key) const {
  if (key.slot < 0 || key.slot >= kSlotsPerCell) {
    std::ostringstream out;
    out << "brain genotype: slot " << key.slot << " of cell (" << key.x << ", " << key.y
        << ") does not exist (slots 0.." << kSlotsPerCell - 1 << ")";
    throw std::out_of_range(out.str());
  }
  return static_cast<std::size_t>(rowOf(key.x, key.y)) * kSlotsPerCell + static_cast<std::size_t>(key.slot);
}

double BrainGenotype::at(int row, int slot) const {
  if (row < 0 || row >= cellCount() || slot < 0 || slot >= kSlotsPerCell) {
    std::ostringstream out;
    out << "brain genotype: (row " << row << ", slot " << slot << ") is outside the " << cellCount() << " x "
        << kSlotsPerCell << " array";
    throw std::out_of_range(out.str());
  }
  return values_[static_cast<std::size_t>(row) * kSlotsPerCell + static_cast<std::size_t>(slot)];
}

std::vector<double> BrainGenotype::read(const CpgLayout& layout) const {
  std::vector<double> weights;
  weights.reserve(layout.parameterKeys().size());
  for (const BrainSlotKey& key : layout.parameterKeys()) {
    weights.push_back(values_[flatIndex(key)]);
  }
  return weights;
}

void BrainGenotype::writeBack(const CpgLayout& layout, const std::vector<double>& weights) {
  const std::string problem = checkWeights(layout, weights);
  if (!problem.empty()) {
    throw std::invalid_argument("brain genotype: cannot write back: " + problem);
  }
  // Resolve every location first, so that a key without a row leaves the genotype untouched.
  std::vector<std::size_t> where;
  where.reserve(weights.size());
  for (const BrainSlotKey& key : layout.parameterKeys()) {
    where.push_back(flatIndex(key));
  }
  for (std::size_t p = 0; p < weights.size(); ++p) {
    values_[where[p]] = weights[p];
  }
}

}  // namespace lamarck
