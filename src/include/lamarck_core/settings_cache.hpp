// The simulation settings of requests (Evaluate, Learn), parsed once per distinct text: a sim
// server or a learner serves the runs of any experiment, each request saying which.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "lamarck_core/config.hpp"

namespace lamarck {

class SettingsCache {
 public:
  struct Entry {
    std::shared_ptr<const Config> config;
    /// The digest of the settings as this program reads them (simulationSettingsYaml of the
    /// parsed configuration): what a response states it ran.
    std::string digest;
  };

  /// The configuration of `settings`. Throws std::runtime_error when the text does not parse,
  /// or when `claimed_digest` is given and is not the text's own.
  Entry get(const std::string& settings, const std::string& claimed_digest);

 private:
  static constexpr std::size_t kMaxEntries = 16;
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;  // by the digest of the text
};

}  // namespace lamarck
