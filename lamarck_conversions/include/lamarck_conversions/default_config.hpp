// Where the suite's default configuration is: the config/ directory that the package lamarck_core
// carries, in the devel space and in the install space alike.
#pragma once

#include <string>

namespace lamarck_conversions {

/// The package that carries config/ (paper.yaml, the test configurations, robots/).
inline constexpr const char* kConfigPackage = "lamarck_core";

/// The path of config/paper.yaml of the package lamarck_core, found through ROS_PACKAGE_PATH
/// (ros::package::getPath). Throws std::runtime_error when the package is not found, e.g.
/// when no workspace's setup.bash is sourced.
std::string defaultConfigPath();

/// `path`, or defaultConfigPath() when `path` is empty (no configuration was given).
std::string configPathOrDefault(const std::string& path);

}  // namespace lamarck_conversions
