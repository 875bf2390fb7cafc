#include "lamarck_core/environment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lamarck_core/random.hpp"

namespace lamarck {

namespace {

/// The stream of a height field's lattice, below its environment's seed.
constexpr std::uint64_t kTerrainStream = 0x7465727261696EULL;

double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }

}  // namespace

int heightFieldSamples(const EnvironmentConfig& e) { return static_cast<int>(std::lround(e.size / e.resolution)) + 1; }

HeightField roughTerrain(const EnvironmentConfig& e) {
  validateEnvironment(e, "environment");
  HeightField field;
  field.samples = heightFieldSamples(e);
  field.size = e.size;
  field.amplitude = e.amplitude;
  // Lattice points at -size/2 + i * feature_size, enough of them to cover the field's far edge.
  const int lattice = static_cast<int>(std::ceil(e.size / e.feature_size - 1e-9)) + 1;
  Rng rng(deriveSeed(e.seed, {kTerrainStream}));
  std::vector<double> values(static_cast<std::size_t>(lattice) * static_cast<std::size_t>(lattice));
  for (double& v : values) {
    v = rng.uniform();
  }
  const auto value = [&](int i, int j) {
    return values[static_cast<std::size_t>(j) * static_cast<std::size_t>(lattice) + static_cast<std::size_t>(i)];
  };
  const auto cell = [&](double coordinate, int& index, double& weight) {
    const double u = (coordinate + e.size / 2.0) / e.feature_size;
    index = std::clamp(static_cast<int>(std::floor(u)), 0, lattice - 2);
    weight = smoothstep(std::clamp(u - index, 0.0, 1.0));
  };
  const auto side = static_cast<std::size_t>(field.samples);
  field.heights.resize(side * side);
  const double step = field.step();
  for (int r = 0; r < field.samples; ++r) {
    int j = 0;
    double wy = 0.0;
    cell(-e.size / 2.0 + r * step, j, wy);
    for (int c = 0; c < field.samples; ++c) {
      int i = 0;
      double wx = 0.0;
      cell(-e.size / 2.0 + c * step, i, wx);
      const double low = value(i, j) + wx * (value(i + 1, j) - value(i, j));
      const double high = value(i, j + 1) + wx * (value(i + 1, j + 1) - value(i, j + 1));
      const double v = low + wy * (high - low);
      field.heights[static_cast<std::size_t>(r) * side + static_cast<std::size_t>(c)] = e.amplitude * (2.0 * v - 1.0);
    }
  }
  return field;
}

std::array<double, 3> slopeNormal(const EnvironmentConfig& e) {
  return {-std::sin(e.angle) * std::cos(e.direction), -std::sin(e.angle) * std::sin(e.direction), std::cos(e.angle)};
}

double groundHeight(const EnvironmentConfig& e, const HeightField* field, double x, double y) {
  switch (e.kind) {
    case EnvironmentKind::kFlat:
      return 0.0;
    case EnvironmentKind::kSlope:
      return std::tan(e.angle) * (x * std::cos(e.direction) + y * std::sin(e.direction));
    case EnvironmentKind::kRough: {
      if (field == nullptr) {
        throw std::invalid_argument("groundHeight: rough ground needs its height field");
      }
      const double step = field->step();
      const double u = std::clamp((x + field->size / 2.0) / step, 0.0, field->samples - 1.0);
      const double w = std::clamp((y + field->size / 2.0) / step, 0.0, field->samples - 1.0);
      const int c = std::min(static_cast<int>(u), field->samples - 2);
      const int r = std::min(static_cast<int>(w), field->samples - 2);
      const double tx = u - c;
      const double ty = w - r;
      const double low = field->at(r, c) + tx * (field->at(r, c + 1) - field->at(r, c));
      const double high = field->at(r + 1, c) + tx * (field->at(r + 1, c + 1) - field->at(r + 1, c));
      return low + ty * (high - low);
    }
  }
  throw std::logic_error("groundHeight: an environment kind without a case");
}

double highestGround(const EnvironmentConfig& e, const HeightField* field, double x0, double x1, double y0, double y1) {
  switch (e.kind) {
    case EnvironmentKind::kFlat:
      return 0.0;
    case EnvironmentKind::kSlope:
      return std::max({groundHeight(e, field, x0, y0), groundHeight(e, field, x1, y0), groundHeight(e, field, x0, y1),
                       groundHeight(e, field, x1, y1)});
    case EnvironmentKind::kRough: {
      if (field == nullptr) {
        throw std::invalid_argument("highestGround: rough ground needs its height field");
      }
      const double step = field->step();
      const auto index = [&](double coordinate, double margin) {
        const double u = (coordinate + field->size / 2.0) / step + margin;
        return std::clamp(static_cast<int>(margin < 0 ? std::floor(u) : std::ceil(u)), 0, field->samples - 1);
      };
      double highest = -field->amplitude;
      for (int r = index(y0, -1.0); r <= index(y1, 1.0); ++r) {
        for (int c = index(x0, -1.0); c <= index(x1, 1.0); ++c) {
          highest = std::max(highest, field->at(r, c));
        }
      }
      return highest;
    }
  }
  throw std::logic_error("highestGround: an environment kind without a case");
}

}  // namespace lamarck
