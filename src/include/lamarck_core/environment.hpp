// The ground of an environment (config.hpp, EnvironmentConfig; docs/environments.md): the height
// field of rough terrain, drawn from its seed, and the height of the ground at a point.
//
// Rough terrain is smoothed value noise: a square lattice of spacing feature_size holds values
// drawn uniformly in [0, 1) from the environment's seed (in lattice order, row by row), and a
// point between four lattice values takes their bilinear blend with smoothstep weights, so the
// blend v stays in [0, 1) and the height amplitude * (2 v - 1) in [-amplitude, amplitude). The
// field samples it every `resolution` metres over a square of side `size` centred on the origin.
// The same environment gives the same field, bit for bit, on every platform (Rng, random.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "lamarck_core/config.hpp"

namespace lamarck {

/// A square height field centred on the origin: `samples` x `samples` heights (m), row-major;
/// row r lies at y = -size/2 + r * step(), column c at x = -size/2 + c * step() (MuJoCo's order of
/// hfield data).
struct HeightField {
  int samples = 0;
  double size = 0.0;
  double amplitude = 0.0;  ///< the bound of |height|
  std::vector<double> heights;

  double step() const { return size / (samples - 1); }
  double at(int row, int column) const {
    return heights[static_cast<std::size_t>(row) * static_cast<std::size_t>(samples) +
                   static_cast<std::size_t>(column)];
  }
};

/// The number of samples a side of an environment's height field has.
int heightFieldSamples(const EnvironmentConfig& environment);

/// The height field of a rough environment (of any environment's rough keys).
HeightField roughTerrain(const EnvironmentConfig& environment);

/// The unit normal of a slope's plane (pointing up).
std::array<double, 3> slopeNormal(const EnvironmentConfig& environment);

/// The height of the ground at (x, y): 0 on flat ground, the plane's on a slope, and on rough
/// ground the bilinear blend of the field's four samples around the point (the edge's beyond it).
/// `field` is roughTerrain(environment), given for rough ground only.
double groundHeight(const EnvironmentConfig& environment, const HeightField* field, double x, double y);

/// The highest point of the ground over the rectangle [x0, x1] x [y0, y1]: on rough ground the
/// highest sample within one sample step of it, an upper bound of any surface through the samples.
double highestGround(const EnvironmentConfig& environment, const HeightField* field, double x0, double x1, double y0,
                     double y1);

}  // namespace lamarck
