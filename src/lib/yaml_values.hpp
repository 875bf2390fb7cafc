// Typed values out of YAML nodes, with errors that name the key, its line and the type expected
// (the configuration and robot file readers share these).
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace lamarck::yaml_values {

/// "line N" of the node in its text, or "" for a node without a position.
std::string lineOf(const YAML::Node& node);
/// What a node holds, for an error message: 'its text', a list, a map or nothing.
std::string describe(const YAML::Node& node);
/// The keys as "a, b and c".
std::string listWords(const std::vector<std::string>& words);

/// The words an error uses for what a value of type T must be.
template <typename T>
const char* typeName();
template <>
inline const char* typeName<int>() {
  return "an integer";
}
template <>
inline const char* typeName<std::uint32_t>() {
  return "a non-negative integer";
}
template <>
inline const char* typeName<double>() {
  return "a number";
}
template <>
inline const char* typeName<bool>() {
  return "true or false";
}
template <>
inline const char* typeName<std::string>() {
  return "a string";
}
template <>
inline const char* typeName<std::vector<std::string>>() {
  return "a list of words";
}
template <>
inline const char* typeName<std::vector<double>>() {
  return "a list of numbers";
}
template <>
inline const char* typeName<std::array<double, 3>>() {
  return "a list of 3 numbers";
}

/// `node` as T. A mismatch throws std::runtime_error:
/// "<prefix>: '<key>' (<where>) must be <type>, not <what it holds>"; `where` defaults to the
/// node's line.
template <typename T>
T valueAs(const YAML::Node& node, const std::string& prefix, const std::string& key, std::string where = "") {
  try {
    // A map or a list is never a scalar, even where yaml-cpp would convert it (a string).
    if (node.IsScalar() || !std::is_same_v<T, std::string>) {
      return node.as<T>();
    }
  } catch (const YAML::Exception&) {  // NOLINT(bugprone-empty-catch): reported below
  }
  if (where.empty()) {
    where = lineOf(node);
  }
  throw std::runtime_error(prefix + ": '" + key + "'" + (where.empty() ? "" : " (" + where + ")") + " must be " +
                           typeName<T>() + ", not " + describe(node));
}

}  // namespace lamarck::yaml_values
