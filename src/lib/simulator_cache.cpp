#include "lamarck_core/simulator_cache.hpp"

#include <algorithm>

namespace lamarck {

std::string SimulatorCache::keyOf(const Body& body, const std::string& settings_digest) {
  std::string key = settings_digest;
  for (const ModuleSpec& m : body.specs()) {
    key += ";" + std::to_string(m.type) + "," + std::to_string(m.rotation) + "," + std::to_string(m.parent) + "," +
           std::to_string(m.slot);
  }
  return key;
}

std::shared_ptr<const Simulator> SimulatorCache::get(const Body& body, const Config& config,
                                                     const std::string& settings_digest) {
  const std::string key = keyOf(body, settings_digest);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found =
        std::find_if(entries_.begin(), entries_.end(), [&key](const auto& entry) { return entry.first == key; });
    if (found != entries_.end()) {
      auto entry = *found;
      entries_.erase(found);
      entries_.push_back(entry);
      return entry.second;
    }
  }
  // Compiled outside the lock: another request may compile the same body meanwhile; both are
  // the same model, and the later one is simply kept.
  auto simulator = std::make_shared<const Simulator>(body, config);
  const std::lock_guard<std::mutex> lock(mutex_);
  ++compiled_;
  entries_.emplace_back(key, simulator);
  while (entries_.size() > capacity_) {
    entries_.pop_front();
  }
  return simulator;
}

std::size_t SimulatorCache::compiled() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return compiled_;
}

}  // namespace lamarck
