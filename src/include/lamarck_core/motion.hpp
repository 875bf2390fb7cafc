// A recorded motion: the whole simulated state (MuJoCo's qpos) of one evaluation at a fixed
// rate, enough to replay the robot without simulating it again. Between two samples the state
// is interpolated: positions and hinge angles linearly, the free joint's orientation by
// spherical linear interpolation of its quaternion.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace lamarck {

/// The free joint's values at the start of every qpos: position (3) and quaternion (4, w first).
constexpr int kFreeJointWidth = 7;

struct Motion {
  double rate = 0.0;          ///< samples per simulated second; 0: nothing recorded
  int qpos_width = 0;         ///< qpos values per sample
  std::vector<double> times;  ///< simulated time of each sample (s), increasing
  std::vector<double> qpos;   ///< qpos_width values per sample

  std::size_t samples() const { return times.size(); }
  bool empty() const { return times.empty(); }
  double duration() const { return times.empty() ? 0.0 : times.back(); }

  /// An empty string, or what makes the motion unusable (sizes, order, width).
  std::string problem() const;

  /// The state at simulated time t, clamped to the recorded span. Requires problem() empty.
  std::vector<double> stateAt(double t) const;
};

/// Spherical linear interpolation of unit quaternions (w, x, y, z) a and b at s in [0, 1], along
/// the shorter arc; the result is normalised.
void slerp(const double* a, const double* b, double s, double* out);

}  // namespace lamarck
