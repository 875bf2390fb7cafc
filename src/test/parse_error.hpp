// What the configuration tests share: the error a configuration text raises.
#pragma once

#include <stdexcept>
#include <string>

#include "lamarck_core/config.hpp"

namespace lamarck_test {

/// The message of the runtime_error that parsing `yaml` throws ("" when it parses).
inline std::string parseError(const std::string& yaml) {
  try {
    lamarck::parseConfig(yaml);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace lamarck_test
