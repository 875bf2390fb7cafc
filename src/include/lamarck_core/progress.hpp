// The progress of a run, for a person watching: how fast it goes, how long it still takes, and
// when a progress line is due.
//
// Nothing here reads a clock: every time is an argument (seconds on one monotonic clock), so the
// estimates and the line rule are deterministic and unit-tested. Nothing here touches a result.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace lamarck {

/// The value of a time estimate that cannot be made yet (nothing learned so far).
inline constexpr double kUnknownSeconds = -1.0;

/// Where a run stands at one moment.
struct ProgressCounts {
  std::size_t generation_done = 0;     ///< newborns of the current generation learned, the bag's included
  std::size_t generation_total = 0;    ///< newborns of the current generation
  std::size_t later_individuals = 0;   ///< newborns of the generations after the current one
  std::size_t learned_here = 0;        ///< newborns with hinges learned by this process (not from a bag)
  std::uint64_t evaluations_here = 0;  ///< vectors the sim servers evaluated for this process so far
  /// Newborns still to learn in the current generation whose body has no hinges: they are not
  /// learned, take no time, and count neither in the pace nor in the time left.
  std::size_t generation_left_without_hinges = 0;
  /// The share of the bodies bred so far without hinges, taken for the later generations.
  double share_without_hinges = 0.0;
  double elapsed_seconds = 0.0;  ///< since this process started
};

/// Rate and time left, at this process's average pace so far: each newborn with hinges still to
/// learn is taken to cost elapsed / learned_here seconds, one without hinges nothing. That pace
/// already includes the Learn requests in flight at once, and the time between generations.
struct ProgressEstimate {
  double evaluations_per_second = 0.0;              ///< 0 before any time has passed
  double eta_generation_seconds = kUnknownSeconds;  ///< left in the current generation
  double eta_run_seconds = kUnknownSeconds;         ///< left in the whole run
};

/// Estimates rate and time left from `counts`. Throws std::invalid_argument when
/// generation_done exceeds generation_total or elapsed_seconds is negative or not finite.
ProgressEstimate estimateProgress(const ProgressCounts& counts);

/// Newborns to learn in the generations after the current one: `generations` in all (the
/// initial population counts as one), each after the first with `offspring` newborns.
/// `current` is the 0-based index of the generation being learned; 0 past the last.
std::size_t laterIndividuals(int generations, int offspring, int current);

/// A duration for people: "45 s", "12 min 05 s", "3 h 07 min", "2 d 04 h"; "unknown" when
/// negative (kUnknownSeconds) or not finite. Rounded to whole seconds.
std::string formatDuration(double seconds);

/// A generation for people, counted from 1 as a run's progress lines and displays count it:
/// generationLabel(3, 30) is "generation 4 of 30" for the generation of index 3 (the bag's
/// numbering, which starts at the initial population's 0).
std::string generationLabel(std::uint32_t index, std::uint32_t generations);

/// When a progress line is due: at most every `min_interval` seconds, and only when something
/// changed since the last line; at least every `max_interval` seconds, changed or not, so that a
/// long stretch without news still shows the run is alive.
class ProgressClock {
 public:
  /// Throws std::invalid_argument unless 0 <= min_interval <= max_interval and max_interval > 0,
  /// both finite. `now` starts the first interval.
  ProgressClock(double min_interval, double max_interval, double now);

  /// Notes that something worth a line happened (a newborn was learned).
  void changed() { changed_ = true; }
  /// Whether a line is due at `now`.
  bool due(double now) const;
  /// The earliest time at which a line becomes due if nothing else changes.
  double nextDue() const;
  /// Notes that a line was written at `now`.
  void logged(double now);

  double minInterval() const { return min_interval_; }
  double maxInterval() const { return max_interval_; }

 private:
  double min_interval_;
  double max_interval_;
  double last_ = 0.0;  // when the last line was written (or the intervals started)
  bool changed_ = false;
};

}  // namespace lamarck
