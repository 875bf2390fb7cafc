#include "lamarck_core/settings_cache.hpp"

#include <stdexcept>

namespace lamarck {

SettingsCache::Entry SettingsCache::get(const std::string& settings, const std::string& claimed_digest) {
  const std::string text_digest = settingsDigest(settings);
  if (!claimed_digest.empty() && claimed_digest != text_digest) {
    throw std::runtime_error("the settings' digest " + claimed_digest + " is not that of their text (" + text_digest +
                             "): the request was garbled");
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = entries_.find(text_digest);
    if (found != entries_.end()) {
      return found->second;
    }
  }
  Entry entry;
  entry.config = std::make_shared<const Config>(configFromSimulationSettings(settings));
  entry.digest = settingsDigest(simulationSettingsYaml(*entry.config));
  const std::lock_guard<std::mutex> lock(mutex_);
  if (entries_.size() >= kMaxEntries) {
    entries_.clear();  // runs rarely switch settings: starting afresh is enough
  }
  entries_.emplace(text_digest, entry);
  return entry;
}

}  // namespace lamarck
