#include "lamarck_core/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace lamarck {

namespace {

constexpr long kSecondsPerMinute = 60;
constexpr long kSecondsPerHour = 60 * kSecondsPerMinute;
constexpr long kSecondsPerDay = 24 * kSecondsPerHour;

std::string twoUnits(long major, const char* major_unit, long minor, const char* minor_unit) {
  char text[64];
  std::snprintf(text, sizeof(text), "%ld %s %02ld %s", major, major_unit, minor, minor_unit);
  return text;
}

}  // namespace

ProgressEstimate estimateProgress(const ProgressCounts& counts) {
  if (counts.generation_done > counts.generation_total) {
    throw std::invalid_argument("progress: " + std::to_string(counts.generation_done) + " of " +
                                std::to_string(counts.generation_total) + " newborns done");
  }
  if (!std::isfinite(counts.elapsed_seconds) || counts.elapsed_seconds < 0.0) {
    throw std::invalid_argument("progress: elapsed time must be finite and non-negative");
  }
  if (counts.generation_left_without_hinges > counts.generation_total - counts.generation_done ||
      !(counts.share_without_hinges >= 0.0 && counts.share_without_hinges <= 1.0)) {
    throw std::invalid_argument("progress: more newborns without hinges than newborns left, or a share outside [0, 1]");
  }
  ProgressEstimate estimate;
  if (counts.elapsed_seconds > 0.0) {
    estimate.evaluations_per_second = static_cast<double>(counts.evaluations_here) / counts.elapsed_seconds;
  }
  const std::size_t left_generation =
      counts.generation_total - counts.generation_done - counts.generation_left_without_hinges;
  const double later = static_cast<double>(counts.later_individuals) * (1.0 - counts.share_without_hinges);
  const double left_run = static_cast<double>(left_generation) + later;
  if (counts.learned_here == 0) {
    // No pace yet; only what is already finished has a known time left.
    estimate.eta_generation_seconds = left_generation == 0 ? 0.0 : kUnknownSeconds;
    estimate.eta_run_seconds = left_run == 0.0 ? 0.0 : kUnknownSeconds;
    return estimate;
  }
  const double seconds_per_newborn = counts.elapsed_seconds / static_cast<double>(counts.learned_here);
  estimate.eta_generation_seconds = static_cast<double>(left_generation) * seconds_per_newborn;
  estimate.eta_run_seconds = left_run * seconds_per_newborn;
  return estimate;
}

std::size_t laterIndividuals(int generations, int offspring, int current) {
  const int later = std::max(0, generations - std::max(0, current) - 1);
  return static_cast<std::size_t>(later) * static_cast<std::size_t>(std::max(0, offspring));
}

std::string generationLabel(std::uint32_t index, std::uint32_t generations) {
  return "generation " + std::to_string(index + 1) + " of " + std::to_string(generations);
}

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) {
    return "unknown";
  }
  const long s = std::lround(seconds);
  if (s < kSecondsPerMinute) {
    return std::to_string(s) + " s";
  }
  if (s < kSecondsPerHour) {
    return twoUnits(s / kSecondsPerMinute, "min", s % kSecondsPerMinute, "s");
  }
  if (s < kSecondsPerDay) {
    return twoUnits(s / kSecondsPerHour, "h", (s % kSecondsPerHour) / kSecondsPerMinute, "min");
  }
  return twoUnits(s / kSecondsPerDay, "d", (s % kSecondsPerDay) / kSecondsPerHour, "h");
}

ProgressClock::ProgressClock(double min_interval, double max_interval, double now)
    : min_interval_(min_interval), max_interval_(max_interval), last_(now) {
  if (!std::isfinite(min_interval) || !std::isfinite(max_interval) || min_interval < 0.0 || max_interval <= 0.0 ||
      min_interval > max_interval) {
    throw std::invalid_argument("progress intervals must satisfy 0 <= min <= max and max > 0 (min " +
                                std::to_string(min_interval) + " s, max " + std::to_string(max_interval) + " s)");
  }
}

bool ProgressClock::due(double now) const {
  const double since = now - last_;
  return (changed_ && since >= min_interval_) || since >= max_interval_;
}

double ProgressClock::nextDue() const { return last_ + (changed_ ? min_interval_ : max_interval_); }

void ProgressClock::logged(double now) {
  last_ = now;
  changed_ = false;
}

}  // namespace lamarck
