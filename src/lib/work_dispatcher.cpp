#include "lamarck_core/work_dispatcher.hpp"

namespace lamarck {

namespace {

/// Rounds of calls a server taking `jobs_per_call` at once needs for `jobs` jobs.
double roundsFor(std::size_t jobs, int jobs_per_call) {
  const auto per_call = static_cast<std::size_t>(jobs_per_call);
  const std::size_t rounds = (jobs + per_call - 1) / per_call;  // whole rounds: rounded up
  return static_cast<double>(rounds);
}

}  // namespace

void CallTimes::record(double seconds, std::size_t jobs, int jobs_per_call) {
  recent_seconds_.push_back(seconds / roundsFor(jobs, jobs_per_call));
  if (recent_seconds_.size() > kRecentCalls) {
    recent_seconds_.pop_front();
  }
}

double CallTimes::secondsPerJob() const {
  return recent_seconds_.empty() ? 0.0 : *std::max_element(recent_seconds_.begin(), recent_seconds_.end());
}

double CallTimes::deadlineFor(std::size_t jobs, int jobs_per_call) const {
  if (recent_seconds_.size() < kMinimumTimedCalls) {
    return settings_.first_deadline;
  }
  return std::max(settings_.deadline_floor,
                  settings_.deadline_factor * secondsPerJob() * roundsFor(jobs, jobs_per_call));
}

}  // namespace lamarck
