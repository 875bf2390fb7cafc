#include "lamarck_evolution/learner_reports.hpp"

namespace lamarck_evolution {

void LearnerReports::heard(const std::string& learner, const std::vector<std::string>& started, TimePoint now) {
  const std::lock_guard<std::mutex> lock(mutex_);
  Report& report = reports_[learner];
  report.heard = now;
  // Keys it no longer names are done; a key named again later is a request started again.
  std::map<std::string, TimePoint> serving;
  for (const std::string& key : started) {
    const auto seen = report.started.find(key);
    serving.emplace(key, seen == report.started.end() ? now : seen->second);
  }
  report.started = std::move(serving);
}

std::optional<LearnerReports::TimePoint> LearnerReports::lastHeard(const std::string& learner) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto found = reports_.find(learner);
  return found == reports_.end() ? std::nullopt : found->second.heard;
}

std::optional<LearnerReports::TimePoint> LearnerReports::started(const std::string& learner,
                                                                 const std::string& key) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto found = reports_.find(learner);
  if (found == reports_.end()) {
    return std::nullopt;
  }
  const auto serving = found->second.started.find(key);
  if (serving == found->second.started.end()) {
    return std::nullopt;
  }
  return serving->second;
}

}  // namespace lamarck_evolution
