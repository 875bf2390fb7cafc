#include "lamarck_conversions/default_config.hpp"

#include <ros/package.h>

#include <stdexcept>

namespace lamarck_conversions {

std::string defaultConfigPath() {
  const std::string package_path = ros::package::getPath(kConfigPackage);
  if (package_path.empty()) {
    throw std::runtime_error(std::string("the package ") + kConfigPackage +
                             " is not on ROS_PACKAGE_PATH, so the default configuration (its config/paper.yaml) "
                             "is not found: source the workspace's setup.bash, or give a configuration file");
  }
  return package_path + "/config/paper.yaml";
}

std::string configPathOrDefault(const std::string& path) { return path.empty() ? defaultConfigPath() : path; }

}  // namespace lamarck_conversions
