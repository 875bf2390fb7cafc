// What each learner says of itself on its evaluations_done topic: when it was last heard from
// (its heartbeat), and when each request it serves was first seen started. The Learn
// dispatcher's deadlines read it (WorkDispatcher::Server::started and last_heard); it is shared
// with the dispatcher's hooks, which may outlive the evolver by a call left open at shutdown.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "lamarck_core/work_dispatcher.hpp"

namespace lamarck_evolution {

class LearnerReports {
 public:
  using TimePoint = lamarck::DispatchClock::time_point;

  /// A message of `learner` came at `now`, naming the request keys it serves.
  void heard(const std::string& learner, const std::vector<std::string>& started, TimePoint now);
  /// When `learner` was last heard from; none before its first message.
  std::optional<TimePoint> lastHeard(const std::string& learner) const;
  /// When `learner` was first seen serving request `key`; none while it is not serving it.
  std::optional<TimePoint> started(const std::string& learner, const std::string& key) const;

 private:
  struct Report {
    std::optional<TimePoint> heard;
    std::map<std::string, TimePoint> started;
  };
  mutable std::mutex mutex_;
  std::map<std::string, Report> reports_;
};

}  // namespace lamarck_evolution
