#include "text_files.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "body_checks.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/robot_file.hpp"

namespace lamarck_fuzz {

namespace {

bool sameModules(const std::vector<lamarck::ModuleSpec>& a, const std::vector<lamarck::ModuleSpec>& b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].type != b[i].type || a[i].rotation != b[i].rotation || a[i].parent != b[i].parent ||
        a[i].slot != b[i].slot) {
      return false;
    }
  }
  return true;
}

/// Equal values, NaN equal to NaN.
bool sameNumbers(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) {
      return false;
    }
  }
  return true;
}

/// Strict UTF-8: no overlong forms, no surrogates, nothing above U+10FFFF.
bool validUtf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    std::size_t extra = 0;
    std::uint32_t code = 0;
    if (lead < 0x80) {
      ++i;
      continue;
    }
    if (lead >= 0xc2 && lead <= 0xdf) {
      extra = 1;
      code = lead & 0x1fU;
    } else if (lead >= 0xe0 && lead <= 0xef) {
      extra = 2;
      code = lead & 0x0fU;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
      extra = 3;
      code = lead & 0x07U;
    } else {
      return false;
    }
    if (text.size() - i <= extra) {
      return false;
    }
    for (std::size_t k = 1; k <= extra; ++k) {
      const auto c = static_cast<unsigned char>(text[i + k]);
      if ((c & 0xc0U) != 0x80U) {
        return false;
      }
      code = (code << 6U) | (c & 0x3fU);
    }
    const std::uint32_t smallest = extra == 1 ? 0x80 : extra == 2 ? 0x800 : 0x10000;
    if (code < smallest || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) {
      return false;
    }
    i += extra + 1;
  }
  return true;
}

}  // namespace

int fuzzRobotFile(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lamarck::RobotFile robot;
  try {
    robot = lamarck::parseRobotFile(text);
  } catch (const std::runtime_error&) {
    return 0;
  }
  if (!buildAndExercise(robot.modules, robot.brain)) {
    return 0;
  }
  // A valid robot written out reads back the same.
  const lamarck::RobotFile back = lamarck::parseRobotFile(lamarck::robotFileToYaml(robot));
  // yaml-cpp reads bytes that are not UTF-8 verbatim but writes U+FFFD for them (docs/fuzzing.md).
  require(back.name == robot.name || !validUtf8(robot.name), "robot file: the name does not round-trip");
  require(sameModules(back.modules, robot.modules), "robot file: the body does not round-trip");
  require(sameNumbers(back.brain, robot.brain), "robot file: the brain does not round-trip");
  return 0;
}

int fuzzConfig(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lamarck::Config config;
  try {
    config = lamarck::parseConfig(text);
  } catch (const std::runtime_error&) {
    return 0;
  }
  // A valid configuration written out reads back, to the same text.
  const std::string yaml = lamarck::configToYaml(config);
  require(lamarck::configToYaml(lamarck::parseConfig(yaml)) == yaml, "config: configToYaml does not round-trip");
  return 0;
}

}  // namespace lamarck_fuzz
