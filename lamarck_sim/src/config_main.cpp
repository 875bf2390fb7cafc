// config [CONFIG_FILE] [--key SECTION.KEY]
//
// Prints a configuration as the suite reads it: its `base` files merged, every key present (the
// defaults for those left out) and checked; with --key, only that key's value. Scripts read
// settings through it instead of merging the files themselves. Exit status 2 for a file that
// does not read or a key it does not have.
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "lamarck_conversions/default_config.hpp"
#include "lamarck_core/config.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Print a configuration with its base files merged and every key given"};
  std::string config_path;  // empty: the default configuration
  std::string key;
  app.add_option("config", config_path, "configuration file (default: config/paper.yaml of lamarck_core)");
  app.add_option("--key", key, "print only this key, e.g. task.duration");
  CLI11_PARSE(app, argc, argv);
  try {
    const lamarck::Config config = lamarck::loadConfig(lamarck_conversions::configPathOrDefault(config_path));
    const std::string text = lamarck::configToYaml(config);
    if (key.empty()) {
      std::cout << text << "\n";
      return 0;
    }
    YAML::Node node = YAML::Load(text);
    std::istringstream parts(key);
    for (std::string part; std::getline(parts, part, '.');) {
      if (!node.IsMap() || !node[part]) {
        std::cerr << "config: the configuration has no key '" << key << "'\n";
        return 2;
      }
      node = node[part];
    }
    std::cout << YAML::Dump(node) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "config: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
