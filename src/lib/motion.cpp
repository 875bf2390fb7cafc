#include "lamarck_core/motion.hpp"

#include <algorithm>
#include <cmath>

namespace lamarck {

std::string Motion::problem() const {
  if (times.empty()) {
    return "the motion holds no sample";
  }
  if (!(rate > 0.0) || !std::isfinite(rate)) {
    return "the motion's rate must be positive";
  }
  if (qpos_width < kFreeJointWidth) {
    return "a sample has " + std::to_string(qpos_width) + " qpos values, fewer than the free joint's " +
           std::to_string(kFreeJointWidth);
  }
  if (qpos.size() != times.size() * static_cast<std::size_t>(qpos_width)) {
    return "the motion holds " + std::to_string(qpos.size()) + " qpos values for " + std::to_string(times.size()) +
           " samples of " + std::to_string(qpos_width);
  }
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1]))) {
      return "the sample times must be finite and increasing (sample " + std::to_string(k) + ")";
    }
  }
  for (double v : qpos) {
    if (!std::isfinite(v)) {
      return "the motion holds a non-finite state value";
    }
  }
  return {};
}

void slerp(const double* a, const double* b, double s, double* out) {
  double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  // q and -q are the same rotation: go the shorter way round.
  const double sign = dot < 0.0 ? -1.0 : 1.0;
  dot = std::min(1.0, std::fabs(dot));
  double wa = 1.0 - s;
  double wb = s;
  // Nearly equal orientations: linear interpolation is exact to rounding and avoids 0 / 0.
  constexpr double kNearlyParallel = 1e-9;
  const double angle = std::acos(dot);
  if (std::sin(angle) > kNearlyParallel) {
    wa = std::sin((1.0 - s) * angle) / std::sin(angle);
    wb = std::sin(s * angle) / std::sin(angle);
  }
  double norm = 0.0;
  for (int i = 0; i < 4; ++i) {
    out[i] = wa * a[i] + sign * wb * b[i];
    norm += out[i] * out[i];
  }
  norm = std::sqrt(norm);
  for (int i = 0; i < 4; ++i) {
    out[i] /= norm;
  }
}

std::vector<double> Motion::stateAt(double t) const {
  const auto width = static_cast<std::size_t>(qpos_width);
  const auto sampleStart = [&](std::size_t k) { return qpos.begin() + static_cast<std::ptrdiff_t>(k * width); };
  if (t <= times.front()) {
    return {sampleStart(0), sampleStart(1)};
  }
  if (t >= times.back()) {
    return {sampleStart(times.size() - 1), sampleStart(times.size())};
  }
  // The last sample at or before t, and the one after it.
  const auto after = std::upper_bound(times.begin(), times.end(), t);
  const auto k1 = static_cast<std::size_t>(after - times.begin());
  const std::size_t k0 = k1 - 1;
  const double s = (t - times[k0]) / (times[k1] - times[k0]);
  const double* a = qpos.data() + k0 * width;
  const double* b = qpos.data() + k1 * width;
  if (s == 0.0) {
    return {a, a + width};  // exactly on a sample: its recorded values, bit for bit
  }
  std::vector<double> state(width);
  for (std::size_t i = 0; i < width; ++i) {
    state[i] = a[i] + s * (b[i] - a[i]);
  }
  slerp(a + 3, b + 3, s, state.data() + 3);
  return state;
}

}  // namespace lamarck
