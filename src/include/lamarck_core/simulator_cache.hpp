// Compiled models kept between requests: the pieces of one learning ask a sim server for the
// same body with the same settings many times, and compiling its model each time would cost
// more than a short evaluation.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/simulator.hpp"

namespace lamarck {

class SimulatorCache {
 public:
  explicit SimulatorCache(std::size_t capacity = 8) : capacity_(capacity) {}

  /// The simulator of `body` under `config` (whose settings digest is `settings_digest`),
  /// compiled at the first request and shared afterwards (Simulator::evaluate is const and
  /// safe from several threads). Throws what the Simulator constructor throws.
  std::shared_ptr<const Simulator> get(const Body& body, const Config& config, const std::string& settings_digest);

  std::size_t compiled() const;  ///< models compiled so far (for tests)

 private:
  static std::string keyOf(const Body& body, const std::string& settings_digest);

  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::deque<std::pair<std::string, std::shared_ptr<const Simulator>>> entries_;  // most recent last
  std::size_t compiled_ = 0;
};

}  // namespace lamarck
